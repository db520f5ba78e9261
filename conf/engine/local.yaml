name: local
fail_fast: false   # true: re-raise the first failing work unit instead of recording it
progress: true
strict: false      # true: a stage with any failed unit exits 1 (false: only when none finished;
                   # failures stay in its report.json and are counted in the scores)
workers: 1         # processes for the CPU-bound per-unit stages (onboard_masks, fit_gaussians,
                   # render_templates); outputs do not depend on it. Keep 1 on a GPU.
