#include "workbench/source_panel.h"

#include <algorithm>

#include <QButtonGroup>
#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QSerialPortInfo>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>
#include <QVBoxLayout>

namespace imucal::workbench {

namespace {
const double kSpeeds[] = {1.0, 10.0, 50.0, 200.0, 0.0};
const qint32 kBauds[] = {9600, 57600, 115200, 230400, 460800, 921600};
}  // namespace

SourcePanel::SourcePanel(QWidget* parent) : QWidget(parent), kinds_(new QButtonGroup(this)) {
  auto* layout = new QVBoxLayout(this);

  auto* simulated = new QRadioButton(tr("Simulated IMU"));
  auto* replay = new QRadioButton(tr("Replay a log file"));
  auto* serial = new QRadioButton(tr("Serial port"));
  kinds_->addButton(simulated, int(SourceChoice::Kind::Simulated));
  kinds_->addButton(replay, int(SourceChoice::Kind::Replay));
  kinds_->addButton(serial, int(SourceChoice::Kind::Serial));

  speed_ = new QComboBox;
  for (double s : kSpeeds) speed_->addItem(s > 0.0 ? tr("%1× real time").arg(s) : tr("as fast as possible"), s);
  seed_ = new QSpinBox;
  seed_->setRange(1, 1000000);

  logPath_ = new QLineEdit;
  logPath_->setPlaceholderText(tr("IMU log (CSV)"));
  auto* browse = new QPushButton(tr("Browse…"));
  connect(browse, &QPushButton::clicked, this, &SourcePanel::browseLog);
  auto* import = new QPushButton(tr("Import…"));
  import->setObjectName(QStringLiteral("importLog"));
  import->setToolTip(tr("Read a log that other software wrote: say what its columns are, their units and the "
                        "rate; the spec's log section follows"));
  connect(import, &QPushButton::clicked, this, [this]() {
    if (logPath_->text().isEmpty()) browseLog();
    if (!logPath_->text().isEmpty()) emit importRequested(logPath_->text());
  });
  auto* logRow = new QHBoxLayout;
  logRow->addWidget(logPath_);
  logRow->addWidget(browse);
  logRow->addWidget(import);

  port_ = new QComboBox;
  port_->setEditable(true);
  auto* refresh = new QPushButton(tr("Refresh"));
  connect(refresh, &QPushButton::clicked, this, &SourcePanel::refreshPorts);
  auto* portRow = new QHBoxLayout;
  portRow->addWidget(port_, 1);
  portRow->addWidget(refresh);
  baud_ = new QComboBox;
  for (qint32 b : kBauds) baud_->addItem(QString::number(b), b);

  auto* form = new QFormLayout;
  form->addRow(simulated);
  form->addRow(tr("Seed"), seed_);
  form->addRow(replay);
  form->addRow(logRow);
  form->addRow(serial);
  form->addRow(tr("Port"), portRow);
  form->addRow(tr("Baud"), baud_);
  auto* box = new QGroupBox(tr("Data source"));
  box->setLayout(form);
  layout->addWidget(box);
  // The speed is the simulated unit's and the replay's alike, so it sits under neither.
  auto* paceForm = new QFormLayout;
  paceForm->addRow(tr("Speed"), speed_);
  auto* paceNote = new QLabel(tr("for the simulated IMU and a replay; a serial unit runs in real time"));
  paceNote->setWordWrap(true);
  paceForm->addRow(paceNote);
  auto* pace = new QGroupBox(tr("Pace"));
  pace->setLayout(paceForm);
  layout->addWidget(pace);
  // Where the sessions are kept: the user's choice, remembered.
  sessionRoot_ = new QLineEdit;
  sessionRoot_->setObjectName(QStringLiteral("sessionRoot"));
  sessionRoot_->setToolTip(tr("Each session writes a folder here: its spec, plan, raw samples, result and report"));
  connect(sessionRoot_, &QLineEdit::editingFinished, this, [this]() { emit sessionRootChanged(sessionRoot()); });
  auto* chooseRoot = new QPushButton(tr("Choose…"));
  connect(chooseRoot, &QPushButton::clicked, this, [this]() {
    const QString folder = QFileDialog::getExistingDirectory(this, tr("Where session folders go"), sessionRoot());
    if (folder.isEmpty()) return;
    setSessionRoot(folder);
    emit sessionRootChanged(folder);
  });
  auto* rootRow = new QHBoxLayout;
  rootRow->addWidget(sessionRoot_, 1);
  rootRow->addWidget(chooseRoot);
  auto* folders = new QGroupBox(tr("Session folders"));
  folders->setLayout(rootRow);
  layout->addWidget(folders);
  layout->addStretch(1);

  connect(kinds_, &QButtonGroup::idClicked, this, &SourcePanel::updateEnabled);
  refreshPorts();
  setChoice(SourceChoice{});
}

SourceChoice SourcePanel::choice() const {
  SourceChoice c;
  c.kind = SourceChoice::Kind(kinds_->checkedId());
  c.speed = speed_->currentData().toDouble();
  c.seed = static_cast<quint64>(seed_->value());
  c.logPath = logPath_->text();
  c.port = port_->currentText();
  c.baud = baud_->currentData().toInt();
  return c;
}

void SourcePanel::setChoice(const SourceChoice& c) {
  kinds_->button(int(c.kind))->setChecked(true);
  const int speed = speed_->findData(c.speed);
  speed_->setCurrentIndex(speed >= 0 ? speed : 0);
  seed_->setValue(static_cast<int>(c.seed));
  logPath_->setText(c.logPath);
  port_->setCurrentText(c.port);
  const int baud = baud_->findData(c.baud);
  if (baud >= 0) baud_->setCurrentIndex(baud);
  updateEnabled();
}

void SourcePanel::load(const QSettings& settings) {
  SourceChoice c;
  c.kind = SourceChoice::Kind(std::clamp(settings.value(QStringLiteral("source/kind"), 0).toInt(), 0, 2));
  c.speed = settings.value(QStringLiteral("source/speed"), 1.0).toDouble();
  c.seed = settings.value(QStringLiteral("source/seed"), 1).toULongLong();
  c.logPath = settings.value(QStringLiteral("source/log")).toString();
  c.port = settings.value(QStringLiteral("source/port")).toString();
  c.baud = settings.value(QStringLiteral("source/baud"), 115200).toInt();
  setChoice(c);
  setSessionRoot(settings.value(QStringLiteral("session/root"), defaultSessionRoot()).toString());
}

QString SourcePanel::sessionRoot() const { return sessionRoot_->text(); }

void SourcePanel::setSessionRoot(const QString& folder) { sessionRoot_->setText(folder); }

QString SourcePanel::defaultSessionRoot() {
  return QDir(QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation))
      .filePath(QStringLiteral("imucal sessions"));
}

void SourcePanel::save(QSettings& settings) const {
  const SourceChoice c = choice();
  settings.setValue(QStringLiteral("source/kind"), int(c.kind));
  settings.setValue(QStringLiteral("source/speed"), c.speed);
  settings.setValue(QStringLiteral("source/seed"), c.seed);
  settings.setValue(QStringLiteral("source/log"), c.logPath);
  settings.setValue(QStringLiteral("source/port"), c.port);
  settings.setValue(QStringLiteral("source/baud"), c.baud);
  settings.setValue(QStringLiteral("session/root"), sessionRoot());
}

void SourcePanel::refreshPorts() {
  const QString current = port_->currentText();
  port_->clear();
  for (const QSerialPortInfo& info : QSerialPortInfo::availablePorts()) port_->addItem(info.portName());
  port_->setCurrentText(current);
}

void SourcePanel::browseLog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Replay a log"), logPath_->text(),
                                                    tr("IMU logs (*.csv *.txt *.db3);;All files (*)"));
  if (!path.isEmpty()) logPath_->setText(path);
}

void SourcePanel::updateEnabled() {
  const auto kind = SourceChoice::Kind(kinds_->checkedId());
  seed_->setEnabled(kind == SourceChoice::Kind::Simulated);
  speed_->setEnabled(kind != SourceChoice::Kind::Serial);
  logPath_->setEnabled(kind == SourceChoice::Kind::Replay);
  port_->setEnabled(kind == SourceChoice::Kind::Serial);
  baud_->setEnabled(kind == SourceChoice::Kind::Serial);
}

}  // namespace imucal::workbench
