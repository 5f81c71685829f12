#pragma once
// The pages of the report as they are painted: A4 with margins, a footer with the
// title and "page n of N", and a flow of headings, paragraphs, tables and pictures from
// top to bottom that starts a new page when the next block does not fit. Works in the
// PDF's device units; mm() converts. Grey-safe: emphasis is bold text on a light grey
// band, never a colour alone.

#include <functional>
#include <vector>

#include <QFont>
#include <QRectF>
#include <QString>

class QPainter;
class QPdfWriter;

namespace imucal::report {

enum class TextStyle { Title, Heading, Body, Small, Caption, TableHeader, TableCell };

struct TableColumn {
  QString header;
  double widthMm;  ///< relative: the columns are stretched to the body's width
  Qt::Alignment alignment;
};

struct TableRow {
  std::vector<QString> cells;
  bool emphasised = false;  ///< bold on a grey band (a term below target, a difference beyond 3 sigma)
};

class ReportCanvas {
 public:
  /// `pageCount`: the N of "page n of N"; 0 while counting pages (a first pass).
  ReportCanvas(QPdfWriter& writer, QPainter& painter, QString footerTitle, int pageCount);

  QPainter& painter() { return painter_; }
  double mm(double millimetres) const;
  QFont font(TextStyle style) const;

  /// The printable area of a page, below the top and above the footer.
  QRectF body() const;
  /// Where the flow stands, and what is left of the page below it.
  double y() const { return y_; }
  void setY(double y) { y_ = y; }
  double remaining() const;

  /// Finishes the page (its footer) and starts a new one at the top of the body.
  void newPage();
  /// Starts a new page unless `height` fits below the flow: overshoots the body by no more
  /// than kFitToleranceMm, far below what a page shows, so that a height worked out from
  /// remaining() through other units (a rounding error larger) still fits.
  void ensureSpace(double height);
  static constexpr double kFitToleranceMm = 0.001;
  /// Finishes the last page; returns the number of pages.
  int finish();

  /// A heading; a new page first when it would stand alone at the bottom.
  void heading(const QString& text, TextStyle style = TextStyle::Heading);
  /// Word-wrapped text over the body's width (less `insetMm` on each side), breaking
  /// pages between lines as needed.
  void paragraph(const QString& text, TextStyle style = TextStyle::Body, double insetMm = 0.0);
  /// Vertical space.
  void skip(double millimetres) { y_ += mm(millimetres); }
  /// A table with ruled header and rows; the header repeats on each new page.
  void table(const std::vector<TableColumn>& columns, const std::vector<TableRow>& rows);
  /// A block of `height` (device units, as remaining()) across the body width, painted by
  /// `paint` into its rect.
  void block(double height, const std::function<void(QPainter&, const QRectF&)>& paint);

 private:
  void paintFooter();
  /// Device units per mm of TableColumn::widthMm: the columns fill the body's width.
  double columnScale(const std::vector<TableColumn>& columns) const;
  void tableHeader(const std::vector<TableColumn>& columns, double rowHeight);

  QPdfWriter& writer_;
  QPainter& painter_;
  QString footerTitle_;
  int pageCount_;
  int page_ = 1;
  double y_;
};

}  // namespace imucal::report
