# Tests of the PDF report.
