# Reusable Qt widgets (plots, editors, views). Added with the workbench GUI.
