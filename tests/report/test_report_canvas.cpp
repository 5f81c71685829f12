// The report canvas' page breaks: a block as tall as the rest of the page stays on it,
// also when its height went through millimetres and came back a rounding error larger
// (issue 26: on Qt 6 every estimate page broke in two); a block a visible amount taller
// starts a new page.
#include <QPainter>
#include <QPdfWriter>
#include <QTemporaryDir>
#include <QtTest>

#include "report/report_canvas.h"

using imucal::report::ReportCanvas;

class TestReportCanvas : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir dir_;

 private slots:
  void initTestCase() { QVERIFY(dir_.isValid()); }

  void aBlockAsTallAsTheRestStaysOnThePage() {
    QPdfWriter writer(dir_.filePath(QStringLiteral("rest.pdf")));
    QPainter painter(&writer);
    ReportCanvas canvas(writer, painter, QStringLiteral("test"), 0);
    const double top = canvas.body().top(), height = canvas.body().height();
    int largerAfterRoundTrip = 0;
    for (int k = 1; k < 1000; ++k) {
      const double y = top + height * k / 1000.0;
      canvas.setY(y);
      canvas.block(canvas.remaining(), [](QPainter&, const QRectF&) {});
      QCOMPARE(canvas.y(), canvas.body().bottom());  // not a new page's top + the height
      canvas.setY(y);
      const double viaMm = canvas.mm(canvas.remaining() / canvas.mm(1.0));
      if (viaMm > canvas.remaining()) ++largerAfterRoundTrip;
      canvas.block(viaMm, [](QPainter&, const QRectF&) {});
      QCOMPARE(canvas.y(), y + viaMm);
    }
    // The case of the issue happens at these heights, so the test sees it.
    QVERIFY2(largerAfterRoundTrip > 0, "no height came back larger through millimetres");
    QCOMPARE(canvas.finish(), 1);
  }

  void aBlockAVisibleAmountTallerStartsANewPage() {
    QPdfWriter writer(dir_.filePath(QStringLiteral("taller.pdf")));
    QPainter painter(&writer);
    ReportCanvas canvas(writer, painter, QStringLiteral("test"), 0);
    const double y = canvas.body().center().y();
    canvas.setY(y);
    const double taller = canvas.remaining() + canvas.mm(0.05);  // half the thinnest rule
    canvas.block(taller, [](QPainter&, const QRectF&) {});
    QCOMPARE(canvas.y(), canvas.body().top() + taller);
    QCOMPARE(canvas.finish(), 2);
  }
};

QTEST_MAIN(TestReportCanvas)
#include "test_report_canvas.moc"
