# Tests of the workbench: session, data sources, main window.
