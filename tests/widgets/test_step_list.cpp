// The step list: done rows ticked and grey, the current row bold on the highlight, the
// next one marked; the highlight moves on between two steps of the same text.
#include <QImage>
#include <QtTest>

#include "imucal/widgets/step_list.h"

using namespace imucal::widgets;

namespace {

const QString kSame = QStringLiteral("+90\u00B0 about +x  \u2192 -z down");

QStringList plan() {
  return {QStringLiteral("+90\u00B0 about +y  \u2192 -x down"), QStringLiteral("+90\u00B0 about +z  \u2192 -x down"),
          kSame, kSame, QStringLiteral("+90\u00B0 about -y  \u2192 +x down")};
}

bool isDone(const StepList& list, int row) {
  const QListWidgetItem* item = list.item(row);
  return item->text().startsWith(QChar(0x2713)) && !item->font().bold() &&
         item->foreground().color() != list.palette().color(QPalette::Text);
}

bool isNow(const StepList& list, int row) {
  const QListWidgetItem* item = list.item(row);
  return item->text().startsWith(QChar(0x25B6)) && item->font().bold() &&
         item->background().color() == list.palette().color(QPalette::Highlight);
}

bool isNext(const StepList& list, int row) {
  const QListWidgetItem* item = list.item(row);
  return item->text().startsWith(QChar(0x203A)) && !item->font().bold() && item->background().style() == Qt::NoBrush;
}

}  // namespace

class TestStepList : public QObject {
  Q_OBJECT

 private slots:
  void rowsShowTheStepTexts() {
    StepList list;
    list.setSteps(plan());
    QCOMPARE(list.count(), 5);
    for (int row = 0; row < list.count(); ++row) QVERIFY(list.item(row)->text().endsWith(plan()[row]));
    QCOMPARE(list.currentStep(), -1);
    QVERIFY(isNext(list, 0));  // nothing under way yet: the first step is next
    for (int row = 1; row < list.count(); ++row) QVERIFY(!isNow(list, row) && !isDone(list, row));
  }

  void highlightAdvancesBetweenIdenticalSteps() {
    StepList list;
    list.resize(260, 200);
    list.setSteps(plan());
    list.setCurrentStep(2);  // step 3
    QVERIFY(isDone(list, 0));
    QVERIFY(isDone(list, 1));
    QVERIFY(isNow(list, 2));
    QVERIFY(isNext(list, 3));
    QVERIFY(!isNow(list, 4) && !isNext(list, 4) && !isDone(list, 4));
    const QImage atThree = list.grab().toImage();

    list.setCurrentStep(3);  // step 4, the same text
    QVERIFY(isDone(list, 2));
    QVERIFY(isNow(list, 3));
    QVERIFY(isNext(list, 4));
    QVERIFY2(list.grab().toImage() != atThree, "steps 3 and 4 look the same");
  }

  void allDoneAndOutOfRange() {
    StepList list;
    list.setSteps(plan());
    list.setCurrentStep(5);
    for (int row = 0; row < list.count(); ++row) QVERIFY(isDone(list, row));
    list.setCurrentStep(99);
    QCOMPARE(list.currentStep(), 5);
    list.setCurrentStep(-7);
    QCOMPARE(list.currentStep(), -1);
    // New texts keep the current step.
    list.setCurrentStep(1);
    list.setSteps(plan().mid(0, 3));
    QVERIFY(isDone(list, 0));
    QVERIFY(isNow(list, 1));
  }
};

QTEST_MAIN(TestStepList)
#include "test_step_list.moc"
