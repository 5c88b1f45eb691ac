specimen:
  shape: "pr\qism"
