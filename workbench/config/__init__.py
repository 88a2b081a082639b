"""Parameters and their files: the typed params schema and loader, the comment-keeping YAML
editor, and the file watcher that reports edits."""
