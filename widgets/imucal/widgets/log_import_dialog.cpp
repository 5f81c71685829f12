#include "imucal/widgets/log_import_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFontDatabase>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include "imucal/io/imu_log_csv.h"
#include "imucal/io/input_error.h"
#include "imucal/widgets/display_text.h"

namespace imucal::widgets {

namespace {

using Role = LogImport::Role;

constexpr int kShownLines = 15;   ///< of the file, in the preview
constexpr int kShownValues = 3;   ///< per column, in the table

QString roleText(Role role) {
  switch (role) {
    case Role::Ignored: return LogImportDialog::tr("(not used)");
    case Role::Time: return LogImportDialog::tr("time");
    case Role::Counter: return LogImportDialog::tr("sample counter");
    case Role::GyroX: return LogImportDialog::tr("gyro x");
    case Role::GyroY: return LogImportDialog::tr("gyro y");
    case Role::GyroZ: return LogImportDialog::tr("gyro z");
    case Role::AccelX: return LogImportDialog::tr("accelerometer x");
    case Role::AccelY: return LogImportDialog::tr("accelerometer y");
    case Role::AccelZ: return LogImportDialog::tr("accelerometer z");
  }
  return {};
}

QString rateSourceText(const LogImport& import) {
  switch (import.rateSource) {
    case LogImport::RateSource::TimeColumn: return LogImportDialog::tr("from the time column");
    case LogImport::RateSource::Metadata: return LogImportDialog::tr("from the lines before the header");
    case LogImport::RateSource::Spec: break;
  }
  return LogImportDialog::tr("not in the file: the spec's; give the log's");
}

/// Which case the log is: its header line, columns by position, or "Raw:" records.
QString caseText(const LogImport& import) {
  if (import.columns.isEmpty()) return LogImportDialog::tr("No header line and no rows of numbers found.");
  const int line = import.headerLine + 1;
  switch (import.layout) {
    case LogImport::Layout::HeaderLine: return LogImportDialog::tr("Header line: line %1 names the columns.").arg(line);
    case LogImport::Layout::Positions:
      return LogImportDialog::tr("No header line: the columns are taken by position, the rows from line %1 on.")
          .arg(line);
    case LogImport::Layout::RawRecords: break;
  }
  return LogImportDialog::tr(
             "MotionCal \"Raw:\" records from line %1 on: accelerometer, gyro and magnetometer counts, the "
             "magnetometer not used; the scales are the spec's, else MotionCal's (16 counts per °/s, 8192 per g).")
      .arg(line);
}

/// Column c's name as the table shows it: the header's, or its number.
QString columnText(const LogImport& import, int c) {
  return import.layout == LogImport::Layout::Positions ? LogImportDialog::tr("column %1").arg(c + 1)
                                                       : import.columns[c];
}

QComboBox* unitBox(const QStringList& texts) {
  auto* box = new QComboBox;
  box->addItems(texts);
  return box;
}

}  // namespace

LogImportDialog::LogImportDialog(const QString& path, const SensorSpec& spec, QWidget* parent)
    : QDialog(parent),
      path_(path),
      spec_(spec),
      import_(guessLogImport(path, spec)),
      lines_(new QPlainTextEdit),
      layout_(new QLabel),
      header_(new QSpinBox),
      columns_(new QTableWidget),
      timeUnit_(unitBox({tr("s"), tr("ms"), tr("µs")})),
      gyroUnit_(unitBox({tr("°/s"), tr("rad/s"), tr("counts")})),
      accelUnit_(unitBox({tr("m/s²"), tr("g"), tr("counts")})),
      gyroScale_(new QLineEdit),
      accelScale_(new QLineEdit),
      rate_(new QDoubleSpinBox),
      rateSource_(new QLabel),
      check_(new QLabel) {
  setWindowTitle(tr("Import a log: %1").arg(QFileInfo(path).fileName()));
  lines_->setReadOnly(true);
  lines_->setLineWrapMode(QPlainTextEdit::NoWrap);
  lines_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  QStringList first;
  for (int i = 0; i < kShownLines && i < import_.lines.size(); ++i)
    first << tr("%1: %2").arg(i + 1, 3).arg(import_.lines[i]);
  lines_->setPlainText(first.join(QLatin1Char('\n')));
  lines_->setMaximumHeight(lines_->fontMetrics().lineSpacing() * (kShownLines / 2 + 2));

  layout_->setObjectName(QStringLiteral("layout"));
  layout_->setWordWrap(true);
  header_->setRange(1, std::max(1, int(import_.lines.size())));
  header_->setToolTip(tr("The line that names the columns; the lines before it are the logger's own"));
  columns_->setObjectName(QStringLiteral("columns"));
  columns_->setColumnCount(3);
  columns_->setHorizontalHeaderLabels({tr("Column"), tr("First values"), tr("Is")});
  columns_->verticalHeader()->hide();
  columns_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  columns_->horizontalHeader()->setStretchLastSection(true);
  columns_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  rate_->setRange(0.0, 100000.0);
  rate_->setDecimals(3);
  rate_->setSuffix(tr(" Hz"));
  gyroScale_->setPlaceholderText(tr("°/s per count"));
  accelScale_->setPlaceholderText(tr("mg per count"));
  check_->setWordWrap(true);

  auto* units = new QFormLayout;
  units->addRow(tr("Header line"), header_);
  units->addRow(tr("Time in"), timeUnit_);
  auto* gyroRow = new QHBoxLayout;
  gyroRow->addWidget(gyroUnit_);
  gyroRow->addWidget(gyroScale_, 1);
  units->addRow(tr("Gyro in"), gyroRow);
  auto* accelRow = new QHBoxLayout;
  accelRow->addWidget(accelUnit_);
  accelRow->addWidget(accelScale_, 1);
  units->addRow(tr("Accelerometer in"), accelRow);
  auto* rateRow = new QHBoxLayout;
  rateRow->addWidget(rate_);
  rateRow->addWidget(rateSource_, 1);
  units->addRow(tr("Sample rate"), rateRow);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  ok_ = buttons->button(QDialogButtonBox::Ok);
  ok_->setText(tr("Use for the spec"));
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(new QLabel(tr("The first lines of %1:").arg(QFileInfo(path).fileName())));
  layout->addWidget(lines_);
  layout->addWidget(layout_);
  layout->addWidget(columns_, 1);
  layout->addLayout(units);
  layout->addWidget(check_);
  layout->addWidget(buttons);
  resize(720, 620);

  connect(header_, QOverload<int>::of(&QSpinBox::valueChanged), this, [this](int line) {
    if (updating_) return;
    import_.headerLine = line - 1;
    guessColumns(import_, spec_);
    showImport();
  });
  for (QComboBox* box : {timeUnit_, gyroUnit_, accelUnit_})
    connect(box, QOverload<int>::of(&QComboBox::activated), this, [this]() {
      readControls();
      check();
    });
  for (QLineEdit* edit : {gyroScale_, accelScale_})
    connect(edit, &QLineEdit::editingFinished, this, [this]() {
      readControls();
      check();
    });
  connect(rate_, &QDoubleSpinBox::editingFinished, this, [this]() {
    readControls();
    check();
  });
  showImport();
}

void LogImportDialog::showImport() {
  updating_ = true;
  // "Raw:" records are read as MotionCal writes them: their roles and units are fixed.
  const bool fixed = import_.layout == LogImport::Layout::RawRecords;
  layout_->setText(caseText(import_));
  header_->setValue(import_.headerLine + 1);
  header_->setEnabled(import_.layout == LogImport::Layout::HeaderLine);
  gyroUnit_->setEnabled(!fixed);
  accelUnit_->setEnabled(!fixed);
  columns_->setRowCount(static_cast<int>(import_.columns.size()));
  roleBoxes_.clear();
  for (int c = 0; c < import_.columns.size(); ++c) {
    columns_->setItem(c, 0, new QTableWidgetItem(columnText(import_, c)));
    columns_->setItem(c, 1, new QTableWidgetItem(firstValues(import_, c, kShownValues).join(QStringLiteral(", "))));
    auto* box = new QComboBox;
    box->setEnabled(!fixed);
    for (int r = int(Role::Ignored); r <= int(Role::AccelZ); ++r) box->addItem(roleText(Role(r)), r);
    box->setCurrentIndex(box->findData(int(import_.roles[std::size_t(c)])));
    connect(box, QOverload<int>::of(&QComboBox::activated), this, [this]() {
      readControls();
      check();
    });
    columns_->setCellWidget(c, 2, box);
    roleBoxes_.push_back(box);
  }
  timeUnit_->setCurrentIndex(int(import_.timeUnit));
  gyroUnit_->setCurrentIndex(int(import_.gyroUnit));
  accelUnit_->setCurrentIndex(int(import_.accelUnit));
  const QLocale locale;
  gyroScale_->setText(import_.gyroDegPerCount > 0.0 ? locale.toString(import_.gyroDegPerCount, 'g', 12) : QString());
  accelScale_->setText(import_.accelMgPerCount > 0.0 ? locale.toString(import_.accelMgPerCount, 'g', 12) : QString());
  rate_->setValue(import_.sampleRate);
  rateSource_->setText(rateSourceText(import_));
  updating_ = false;
  check();
}

void LogImportDialog::readControls() {
  if (updating_) return;
  for (std::size_t c = 0; c < roleBoxes_.size(); ++c) import_.roles[c] = Role(roleBoxes_[c]->currentData().toInt());
  import_.timeUnit = LogImport::TimeUnit(timeUnit_->currentIndex());
  import_.gyroUnit = LogImport::GyroUnit(gyroUnit_->currentIndex());
  import_.accelUnit = LogImport::AccelUnit(accelUnit_->currentIndex());
  const QLocale locale;
  bool ok = false;
  const double gyro = locale.toDouble(gyroScale_->text(), &ok);
  import_.gyroDegPerCount = ok ? gyro : 0.0;
  const double accel = locale.toDouble(accelScale_->text(), &ok);
  import_.accelMgPerCount = ok ? accel : 0.0;
  if (rate_->value() != import_.sampleRate) {
    import_.sampleRate = rate_->value();
    import_.rateSource = LogImport::RateSource::Spec;  // given by the user
    rateSource_->setText(tr("as given"));
  }
}

void LogImportDialog::setRole(int column, LogImport::Role role) {
  roleBoxes_.at(std::size_t(column))->setCurrentIndex(roleBoxes_[std::size_t(column)]->findData(int(role)));
  readControls();
  check();
}

void LogImportDialog::setSampleRate(double hz) {
  rate_->setValue(hz);
  readControls();
  check();
}

void LogImportDialog::setCountScales(double gyroDegPerCount, double accelMgPerCount) {
  const QLocale locale;
  gyroScale_->setText(locale.toString(gyroDegPerCount, 'g', 17));
  accelScale_->setText(locale.toString(accelMgPerCount, 'g', 17));
  readControls();
  check();
}

SensorSpec LogImportDialog::spec() const { return withLogImport(spec_, import_); }

void LogImportDialog::check() {
  reads_ = false;
  gyroScale_->setEnabled(import_.gyroUnit == LogImport::GyroUnit::Counts);
  accelScale_->setEnabled(import_.accelUnit == LogImport::AccelUnit::Counts);
  timeUnit_->setEnabled(import_.columnOf(Role::Time) >= 0);
  if (!import_.problem.isEmpty() && import_.columns.isEmpty()) {
    check_->setText(import_.problem);
  } else {
    try {
      const io::ImuLog log = io::readImuLog(path_.toStdString(), spec());
      reads_ = log.samples.size() >= 2;
      check_->setText(tr("Reads: %1 samples, %2 s.")
                          .arg(QLocale().toString(qlonglong(log.samples.size())))
                          .arg(fixedText(log.samples.back().t - log.samples.front().t, 1)));
    } catch (const io::InputError& error) {
      check_->setText(tr("Does not read yet: %1").arg(QString::fromStdString(error.reason())));
    }
  }
  check_->setStyleSheet(reads_ ? QStringLiteral("color: #1b5e20;") : QStringLiteral("color: #b00000;"));
  ok_->setEnabled(reads_);
}

QString LogImportDialog::checkText() const { return check_->text(); }

QString LogImportDialog::layoutText() const { return layout_->text(); }

}  // namespace imucal::widgets
