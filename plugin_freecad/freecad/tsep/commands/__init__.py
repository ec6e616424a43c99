"""The workbench's commands, one per file (registered by init_gui)."""
