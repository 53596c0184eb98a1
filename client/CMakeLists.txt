# Helm, instructor CLI, visual channel and debrief clients arrive with later issues.
