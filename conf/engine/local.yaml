name: local
fail_fast: false   # true: re-raise the first failing work unit instead of recording it
progress: true
strict: false      # true: a stage with any failed unit exits 1 (false: only when none finished;
                   # failures stay in its report.json and are counted in the scores)
workers: 1         # processes for the CPU-bound per-unit stages (onboard_masks, fit_gaussians,
                   # render_templates); outputs do not depend on it. Keep 1 on a GPU.
redo: false        # true: redo every unit of this run, done or not (a unit is otherwise redone
                   # only when its outputs, its record in .done/ or one of its inputs changed)
lock_wait_s: 0     # another run holds the stage's output folder: wait this long, then stop
report_reserve_mb: 4  # disk space set aside at the start so report.json is written on a full disk
