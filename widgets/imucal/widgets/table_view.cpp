#include "imucal/widgets/table_view.h"

#include <QHeaderView>
#include <QTableView>

namespace imucal::widgets {

void setUpReadOnlyTable(QTableView& view) {
  view.setEditTriggers(QAbstractItemView::NoEditTriggers);
  view.setSelectionBehavior(QAbstractItemView::SelectRows);
  view.setWordWrap(false);
  view.verticalHeader()->hide();
  view.horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  view.horizontalHeader()->setStretchLastSection(true);
}

void fitTableToContents(QTableView& view) {
  QHeaderView& header = *view.horizontalHeader();
  view.setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  view.setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  // A stretched last section would keep the width of the view, not of its contents.
  const bool stretch = header.stretchLastSection();
  header.setStretchLastSection(false);
  view.resizeColumnsToContents();
  view.resizeRowsToContents();
  const int width = 2 * view.frameWidth() + header.length();
  const int height = 2 * view.frameWidth() + header.sizeHint().height() + view.verticalHeader()->length();
  header.setStretchLastSection(stretch);
  view.resize(width, height);
}

}  // namespace imucal::widgets
