#pragma once
// The setup shared by the workbench's read-only tables (plan, comparison).

class QTableView;

namespace imucal::widgets {

/// Read-only, whole rows selected, no row numbers, columns as wide as their contents,
/// the last one taking the rest of the width.
void setUpReadOnlyTable(QTableView& view);

/// Resizes a table with a model to show every row and column without scroll bars (for
/// pictures and reports, where nothing can be scrolled).
void fitTableToContents(QTableView& view);

}  // namespace imucal::widgets
