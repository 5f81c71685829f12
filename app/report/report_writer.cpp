#include "report/report_writer.h"

#include <QBuffer>
#include <QPainter>
#include <QPdfWriter>
#include <stdexcept>

#include "imucal/io/atomic_file.h"
#include "report/report_sections.h"
#include "report/report_text.h"

namespace imucal::report {

namespace {

constexpr int kResolution = 300;  // dpi of the device units the pages are laid out in

/// Paints the whole report into `device`; returns its page count. `pageCount` is the
/// N of "page n of N", 0 when not known yet.
int paintReport(QIODevice& device, const ReportInput& input, int pageCount, const std::string& path) {
  QPdfWriter writer(&device);
  writer.setPageSize(QPageSize(QPageSize::A4));
  writer.setPageMargins(QMarginsF(0.0, 0.0, 0.0, 0.0));
  writer.setResolution(kResolution);
  const QString title = reportTitle(input);
  writer.setTitle(title);
  writer.setCreator(QStringLiteral("imucal"));
  QPainter painter;
  if (!painter.begin(&writer)) throw std::runtime_error(path + ": cannot paint the PDF");
  ReportCanvas canvas(writer, painter, Report::tr("%1 · %2").arg(title, QString::fromStdString(input.spec.name)),
                      pageCount);
  paintTitlePage(canvas, input);
  paintPlanPages(canvas, input);
  paintResultPage(canvas, input);
  paintEstimatePages(canvas, input);
  paintComparisonPage(canvas, input);
  paintNoisePage(canvas, input);
  paintNotesPages(canvas, input);
  const int pages = canvas.finish();
  painter.end();
  return pages;
}

}  // namespace

int writeReportPdf(const ReportInput& input, const QString& path) {
  const std::string file = path.toStdString();
  // A first pass counts the pages, so that each page can say "page n of N".
  QBuffer counting;
  counting.open(QIODevice::WriteOnly);
  const int pages = paintReport(counting, input, 0, file);

  // Painted into memory, written through the one checked writer: QPdfWriter does not
  // see a short write to a file.
  QBuffer pdf;
  pdf.open(QIODevice::WriteOnly);
  paintReport(pdf, input, pages, file);
  io::writeFileAtomically(file, std::string_view(pdf.data().constData(), static_cast<std::size_t>(pdf.data().size())));
  return pages;
}

}  // namespace imucal::report
