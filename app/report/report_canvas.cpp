#include "report/report_canvas.h"

#include <algorithm>
#include <numeric>
#include <utility>

#include <QFontMetricsF>
#include <QPainter>
#include <QPdfWriter>
#include <QTextLayout>

#include "report/report_text.h"

namespace imucal::report {

namespace {

constexpr double kMarginSideMm = 18.0;
constexpr double kMarginTopMm = 15.0;
constexpr double kMarginBottomMm = 12.0;
constexpr double kFooterMm = 8.0;       // the footer band above the bottom margin
constexpr double kCellPaddingMm = 1.2;  // text off a table cell's edges

const QColor kInk(20, 20, 20);
const QColor kRule(110, 110, 110);
const QColor kEmphasisBand(222, 222, 222);

}  // namespace

ReportCanvas::ReportCanvas(QPdfWriter& writer, QPainter& painter, QString footerTitle, int pageCount)
    : writer_(writer), painter_(painter), footerTitle_(std::move(footerTitle)), pageCount_(pageCount) {
  y_ = body().top();
}

double ReportCanvas::mm(double millimetres) const { return millimetres * writer_.resolution() / 25.4; }

QFont ReportCanvas::font(TextStyle style) const {
  QFont font(QStringLiteral("DejaVu Sans"));
  font.setStyleHint(QFont::SansSerif);
  switch (style) {
    case TextStyle::Title: font.setPointSizeF(20.0); font.setBold(true); break;
    case TextStyle::Heading: font.setPointSizeF(13.0); font.setBold(true); break;
    case TextStyle::Body: font.setPointSizeF(9.5); break;
    case TextStyle::Small: font.setPointSizeF(8.0); break;
    case TextStyle::Caption: font.setPointSizeF(8.0); break;  // the smallest text that reads in print
    case TextStyle::TableHeader: font.setPointSizeF(8.5); font.setBold(true); break;
    case TextStyle::TableCell: font.setPointSizeF(8.5); break;
  }
  return font;
}

QRectF ReportCanvas::body() const {
  const double width = writer_.width(), height = writer_.height();
  return QRectF(mm(kMarginSideMm), mm(kMarginTopMm), width - 2.0 * mm(kMarginSideMm),
                height - mm(kMarginTopMm) - mm(kMarginBottomMm + kFooterMm));
}

double ReportCanvas::remaining() const { return body().bottom() - y_; }

void ReportCanvas::newPage() {
  paintFooter();
  writer_.newPage();
  ++page_;
  y_ = body().top();
}

void ReportCanvas::ensureSpace(double height) {
  if (height > remaining() + mm(kFitToleranceMm) && y_ > body().top()) newPage();
}

int ReportCanvas::finish() {
  paintFooter();
  return page_;
}

void ReportCanvas::paintFooter() {
  const QRectF band(body().left(), body().bottom() + mm(0.4 * kFooterMm), body().width(), mm(0.6 * kFooterMm));
  painter_.save();
  painter_.setPen(QPen(kRule, mm(0.2)));
  painter_.drawLine(band.topLeft(), band.topRight());
  painter_.setFont(font(TextStyle::Small));
  painter_.setPen(kInk);
  painter_.drawText(band, Qt::AlignLeft | Qt::AlignBottom, footerTitle_);
  const QString number = pageCount_ > 0 ? Report::tr("page %1 of %2").arg(page_).arg(pageCount_)
                                        : Report::tr("page %1").arg(page_);
  painter_.drawText(band, Qt::AlignRight | Qt::AlignBottom, number);
  painter_.restore();
}

void ReportCanvas::heading(const QString& text, TextStyle style) {
  const QFontMetricsF metrics(font(style), &writer_);
  // Keep a heading with at least a few lines of what follows it.
  ensureSpace(metrics.lineSpacing() * 1.6 + mm(20.0));
  if (y_ > body().top()) y_ += mm(3.0);
  paragraph(text, style);
  y_ += mm(1.5);
}

void ReportCanvas::paragraph(const QString& text, TextStyle style, double insetMm) {
  QTextLayout layout(text, font(style), &writer_);
  QTextOption option;
  option.setWrapMode(QTextOption::WordWrap);
  layout.setTextOption(option);
  const double left = body().left() + mm(insetMm);
  const double width = body().width() - 2.0 * mm(insetMm);
  painter_.save();
  painter_.setPen(kInk);
  layout.beginLayout();
  double top = 0.0;
  for (QTextLine line = layout.createLine(); line.isValid(); line = layout.createLine()) {
    line.setLineWidth(width);
    line.setPosition(QPointF(0.0, top));
    top += line.height();
  }
  layout.endLayout();
  for (int i = 0; i < layout.lineCount(); ++i) {
    const QTextLine line = layout.lineAt(i);
    ensureSpace(line.height());
    line.draw(&painter_, QPointF(left, y_ - line.y()));
    y_ += line.height();
  }
  painter_.restore();
}

double ReportCanvas::columnScale(const std::vector<TableColumn>& columns) const {
  const double total = std::accumulate(columns.begin(), columns.end(), 0.0,
                                       [](double sum, const TableColumn& c) { return sum + c.widthMm; });
  return body().width() / total;
}

void ReportCanvas::tableHeader(const std::vector<TableColumn>& columns, double rowHeight) {
  const double scale = columnScale(columns);
  painter_.setFont(font(TextStyle::TableHeader));
  painter_.setPen(kInk);
  double x = body().left();
  for (const TableColumn& c : columns) {
    const double w = c.widthMm * scale;
    painter_.drawText(QRectF(x + mm(kCellPaddingMm), y_, w - 2.0 * mm(kCellPaddingMm), rowHeight),
                      c.alignment | Qt::AlignVCenter, c.header);
    x += w;
  }
  y_ += rowHeight;
  painter_.setPen(QPen(kInk, mm(0.35)));
  painter_.drawLine(QPointF(body().left(), y_), QPointF(body().right(), y_));
}

void ReportCanvas::table(const std::vector<TableColumn>& columns, const std::vector<TableRow>& rows) {
  const double rowHeight = 1.5 * QFontMetricsF(font(TextStyle::TableCell), &writer_).lineSpacing();
  const double scale = columnScale(columns);
  painter_.save();
  ensureSpace(3.0 * rowHeight);
  tableHeader(columns, rowHeight);
  for (const TableRow& row : rows) {
    if (rowHeight > remaining()) {
      newPage();
      tableHeader(columns, rowHeight);
    }
    const QRectF band(body().left(), y_, body().width(), rowHeight);
    if (row.emphasised) painter_.fillRect(band, kEmphasisBand);
    QFont cellFont = font(TextStyle::TableCell);
    cellFont.setBold(row.emphasised);
    painter_.setFont(cellFont);
    painter_.setPen(kInk);
    double x = body().left();
    for (std::size_t k = 0; k < columns.size() && k < row.cells.size(); ++k) {
      const double w = columns[k].widthMm * scale;
      painter_.drawText(QRectF(x + mm(kCellPaddingMm), y_, w - 2.0 * mm(kCellPaddingMm), rowHeight),
                        columns[k].alignment | Qt::AlignVCenter, row.cells[k]);
      x += w;
    }
    y_ += rowHeight;
    painter_.setPen(QPen(kRule, mm(0.1)));
    painter_.drawLine(QPointF(body().left(), y_), QPointF(body().right(), y_));
  }
  painter_.restore();
  y_ += mm(2.0);
}

void ReportCanvas::block(double height, const std::function<void(QPainter&, const QRectF&)>& paint) {
  ensureSpace(height);
  const QRectF rect(body().left(), y_, body().width(), height);
  painter_.save();
  paint(painter_, rect);
  painter_.restore();
  y_ += height;
}

}  // namespace imucal::report
