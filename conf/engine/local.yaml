name: local
fail_fast: false   # true: re-raise the first failing work unit instead of recording it
progress: true
