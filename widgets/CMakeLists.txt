# imucal_widgets: reusable Qt widgets over imucal_core (DESIGN.md section 10): the spec
# panel, cube view, Qwt convergence plots and the plan and comparison tables. It links
# Qt Widgets and Qwt::Qwt (found in cmake/ImucalQt.cmake); the first widget arrives with
# the widgets issue.
