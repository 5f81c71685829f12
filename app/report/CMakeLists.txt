# imucal_report: the PDF report (DESIGN.md section 10), drawn with the widgets' cube and
# plot rendering, for the workbench's export and `imucal report`.
