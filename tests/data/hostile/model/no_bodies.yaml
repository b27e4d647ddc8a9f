format_version: 1
name: tiny
bodies: []
