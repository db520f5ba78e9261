# synth_hopev2 at size tiny (2 scenes of 2 images, 3 onboarding frames): the ci experiment's
# dataset. A name of its own, so that its outputs (outputs/bop/synth_hopev2_tiny,
# outputs/synth_hopev2_tiny/) never overwrite the demo's synth_hopev2 ones: experiments do not
# share outputs that differ (pipeline.nightly.experiment.claim_outputs).
defaults:
  - synth_hopev2
  - _self_
name: synth_hopev2_tiny
synth:
  size: tiny
