format_version: 1
nam