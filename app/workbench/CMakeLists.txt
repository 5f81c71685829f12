# imucal-workbench: the guided calibration session (DESIGN.md sections 1, 10, 11).
