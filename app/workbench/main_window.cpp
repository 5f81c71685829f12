#include "workbench/main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QCloseEvent>
#include <QShowEvent>
#include <QDateTime>
#include <QDir>
#include <QGuiApplication>
#include <QScreen>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QStyle>
#include <QUrl>
#include <QTabWidget>
#include <QTableView>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>

#include "imucal/discrete/comparison.h"
#include "imucal/filter/covariance_analysis.h"
#include "imucal/plan/plan_target.h"
#include "imucal/io/calibration_result_json.h"
#include "imucal/io/imu_log_csv.h"
#include "imucal/io/imu_log_file.h"
#include "imucal/io/input_error.h"
#include "imucal/io/sensor_spec_json.h"
#include "imucal/widgets/comparison_table_model.h"
#include "imucal/widgets/log_import_dialog.h"
#include "imucal/widgets/spec_fields.h"
#include "imucal/widgets/estimate_plot.h"
#include "imucal/widgets/observability_plot.h"
#include "imucal/widgets/plan_table_model.h"
#include "imucal/widgets/spec_panel.h"
#include "imucal/widgets/table_view.h"
#include "imucal/widgets/term_groups.h"
#include "workbench/findings_panel.h"
#include "workbench/guidance_panel.h"
#include "workbench/plan_panel.h"
#include "workbench/language.h"
#include "workbench/problem_bar.h"
#include "workbench/replay_source.h"
#include "report/discrete_input.h"
#include "workbench/results_pane.h"
#include "workbench/serial_source.h"
#include "workbench/calibration_export_files.h"
#include "workbench/session_report.h"
#include "workbench/source_panel.h"

namespace imucal::workbench {

namespace {

/// `content` in a scroll area, so that its minimum size does not set the window's.
QScrollArea* scrolled(QWidget* content) {
  auto* area = new QScrollArea;
  area->setWidget(content);
  area->setWidgetResizable(true);
  area->setFrameShape(QFrame::NoFrame);
  return area;
}

/// px beside the spec panel's narrowest layout (which has its own scroll bar): room
/// for four-digit values in its fields.
constexpr int kSpecPanelRoom = 32;

constexpr int kSuccessMessageMs = 15000;  ///< how long a success stays in the status bar
constexpr double kScreenShare = 0.92;     ///< of the screen's width and height, on the first run
constexpr QSize kEstimatePlotMinimum(260, 200);  ///< px; below it the estimates tab scrolls down

}  // namespace

MainWindow::MainWindow(QSettings& settings, QWidget* parent)
    : QMainWindow(parent),
      settings_(settings),
      planModel_(std::make_unique<widgets::PlanTableModel>()),
      comparisonModel_(std::make_unique<widgets::ComparisonTableModel>()) {
  setWindowTitle(tr("imucal workbench"));
  confirm_ = [this](const QString& question) {
    return QMessageBox::question(this, windowTitle(), question) == QMessageBox::Yes;
  };
  askQuit_ = [this](const QString& question) {
    QMessageBox box(QMessageBox::Question, windowTitle(), question, QMessageBox::NoButton, this);
    QPushButton* keep = box.addButton(tr("Stop and keep the partial result"), QMessageBox::AcceptRole);
    QPushButton* discard = box.addButton(tr("Quit without a result"), QMessageBox::DestructiveRole);
    box.addButton(QMessageBox::Cancel);
    box.setDefaultButton(keep);
    box.exec();
    return box.clickedButton() == keep      ? QuitAnswer::KeepPartial
           : box.clickedButton() == discard ? QuitAnswer::Discard
                                            : QuitAnswer::Cancel;
  };
  splitter_ = new QSplitter(Qt::Horizontal);
  left_ = makeLeft();
  splitter_->addWidget(left_);
  guidance_ = new GuidancePanel;
  splitter_->addWidget(guidance_);
  splitter_->addWidget(makeRight());
  splitter_->setStretchFactor(0, 0);
  splitter_->setStretchFactor(1, 1);
  splitter_->setStretchFactor(2, 2);

  problemBar_ = new ProblemBar;
  auto* central = new QWidget;
  auto* centralLayout = new QVBoxLayout(central);
  centralLayout->setContentsMargins(0, 0, 0, 0);
  centralLayout->setSpacing(2);
  centralLayout->addWidget(problemBar_);
  centralLayout->addWidget(splitter_, 1);
  setCentralWidget(central);
  makeActions();

  folderLabel_ = new QLabel;
  folderLabel_->setTextFormat(Qt::RichText);
  folderLabel_->setOpenExternalLinks(true);  // the file manager, on the folder
  rateLabel_ = new QLabel;
  lostLabel_ = new QLabel;
  healthLabel_ = new QLabel;
  statusBar()->addWidget(folderLabel_);
  statusBar()->addPermanentWidget(rateLabel_);
  statusBar()->addPermanentWidget(lostLabel_);
  statusBar()->addPermanentWidget(healthLabel_);

  Session& session = controller_.session();
  connect(&session, &Session::guidanceChanged, this, [this]() { guidance_->show(controller_.session()); });
  connect(&session, &Session::stateChanged, this, &MainWindow::onStateChanged);
  connect(&session, &Session::planChanged, this, [this]() {
    showPlan();
    guidance_->show(controller_.session());
  });
  connect(guidance_, &GuidancePanel::extraTurnsAccepted, &controller_, &SessionController::acceptExtraTurns);
  connect(guidance_, &GuidancePanel::extraTurnsDeclined, &controller_, &SessionController::declineExtraTurns);
  connect(&session, &Session::rotationStarted, this,
          [this]() { setRotationTimes(controller_.session().rotationTimes()); });
  connect(&controller_, &SessionController::sessionReset, this, [this]() {
    buffer_.clear();
    resultsPane_->clear();
    showFindings();
    observabilityPlot_->clearPrediction();
    comparisonModel_->clear();
    discrete_.reset();
    setRotationTimes({});
    for (widgets::EstimatePlot* plot : estimatePlots_) plot->clearTruth();  // the last unit's
    showFolder();
  });
  connect(&controller_, &SessionController::snapshotsArrived, this, [this](const SnapshotBatch& batch) {
    buffer_.append(batch);
    if (!batch.empty() && !controller_.result()) resultsPane_->showLive(batch.back(), controller_.truth());
  });
  connect(&session, &Session::attitudeMeasured, this, [this]() {
    if (!predictionAligned_) {
      // The plan's time 0 is the session's first sample (a log's clock need not start at 0).
      std::vector<double> times = predicted_.times;
      for (double& t : times) t += controller_.session().startTime();
      observabilityPlot_->setPrediction(times, predicted_.degrees);
      predictionAligned_ = true;
    }
    const AttitudeTracker& measured = controller_.session().measured();
    guidance_->showLive(measured.attitude(), measured.turnedAngle(), measured.turnRate());
  });
  connect(&controller_, &SessionController::stageChanged, this, [this](const QString& stage) {
    buffer_.clear();
    stageLabel_->setText(tr("Plots: %1").arg(stage));
  });
  connect(&controller_, &SessionController::statusChanged, this, &MainWindow::onStatus);
  connect(&controller_, &SessionController::resultReady, this, &MainWindow::onResult);
  connect(&controller_, &SessionController::problem, this, &MainWindow::showProblem);
  connect(specPanel_, &widgets::SpecPanel::specChanged, this, [this](const SensorSpec& spec) {
    // A valid spec: what was said of the one before no longer stands.
    problemBar_->clear();
    logWarnings_.clear();
    if (!controller_.session().isRunning()) controller_.newSession(spec);
    estimatePlots_.back()->setVisible(spec.hasGSensitivity());  // the G group
    observabilityPlot_->setTermCount(spec.termCount());
  });

  // What the last run left: layout, source, spec.
  if (!restoreGeometry(settings_.value(QStringLiteral("window/geometry")).toByteArray())) fitScreen();
  restoreState(settings_.value(QStringLiteral("window/state")).toByteArray());
  splitterRestored_ = splitter_->restoreState(settings_.value(QStringLiteral("window/splitter")).toByteArray());
  sourcePanel_->load(settings_);
  planPanel_->load(settings_);
  controller_.setPlanOptions(planPanel_->options());
  controller_.setSessionRoot(sourcePanel_->sessionRoot());
  connect(sourcePanel_, &SourcePanel::sessionRootChanged, this,
          [this](const QString& folder) { controller_.setSessionRoot(folder); });
  connect(sourcePanel_, &SourcePanel::importRequested, this, [this](const QString& path) { importLog(path); });
  connect(planPanel_, &PlanPanel::methodChanged, this, [this]() {
    controller_.setPlanOptions(planPanel_->options());
    planPanel_->save(settings_);
  });
  connect(findings_, &FindingsPanel::changeRequested, this, &MainWindow::calibrateAgainWith);
  SensorSpec spec = widgets::defaultPresetSpec();
  const QByteArray savedSpec = settings_.value(QStringLiteral("spec")).toByteArray();
  if (!savedSpec.isEmpty()) {
    try {
      spec = io::parseSensorSpec(savedSpec, "settings");
    } catch (const io::InputError& error) {
      showProblem(tr("the spec of the last run does not read (%1); the default preset is used")
                      .arg(QString::fromStdString(error.reason())));
    }
  }
  specPanel_->setSpec(spec);
  controller_.newSession(spec);
  estimatePlots_.back()->setVisible(spec.hasGSensitivity());
  observabilityPlot_->setTermCount(spec.termCount());
  onStateChanged(session.state());
  guidance_->show(session);
}

MainWindow::~MainWindow() { controller_.stop(); }

void MainWindow::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  if (splitterRestored_) return;
  // Nothing saved: spec and source, cube and steps, plots, the plots getting the most,
  // at the width the window first shows with.
  splitter_->setSizes({int(0.28 * width()), int(0.27 * width()), int(0.45 * width())});
  splitterRestored_ = true;
}

void MainWindow::fitScreen() {
  const QScreen* screen = QGuiApplication::primaryScreen();
  if (!screen) return;
  // Most of the screen, centred: the plots are what needs the room.
  const QRect available = screen->availableGeometry();
  const QSize size = available.size() * kScreenShare;
  setGeometry(QStyle::alignedRect(Qt::LeftToRight, Qt::AlignCenter, size, available));
}

QWidget* MainWindow::makeLeft() {
  auto* tabs = new QTabWidget;
  specPanel_ = new widgets::SpecPanel;
  // The spec panel scrolls down, never sideways: the panel is as wide as its fields.
  QScrollArea* specArea = scrolled(specPanel_);
  specArea->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  specArea->setMinimumWidth(specPanel_->minimumSizeHint().width() + kSpecPanelRoom);
  tabs->addTab(specArea, tr("Spec"));
  planPanel_ = new PlanPanel(*planModel_);
  tabs->addTab(planPanel_, tr("Plan"));
  sourcePanel_ = new SourcePanel;
  tabs->addTab(sourcePanel_, tr("Source"));
  return tabs;
}

QWidget* MainWindow::makeRight() {
  auto* right = new QWidget;
  auto* column = new QVBoxLayout(right);
  column->setContentsMargins(0, 0, 0, 0);
  stageLabel_ = new QLabel;
  stageLabel_->setWordWrap(true);
  column->addWidget(stageLabel_);
  rightTabs_ = new QTabWidget;
  column->addWidget(rightTabs_, 1);
  observabilityPlot_ = new widgets::ObservabilityPlot(buffer_);
  rightTabs_->addTab(observabilityPlot_, tr("Observability"));

  auto* estimates = new QWidget;
  auto* grid = new QGridLayout(estimates);
  for (std::size_t i = 0; i < widgets::kTermGroups.size(); ++i) {
    auto* plot = new widgets::EstimatePlot(buffer_, widgets::kTermGroups[i]);
    plot->setMinimumSize(kEstimatePlotMinimum);  // six fit the pane at 1920 x 1080
    estimatePlots_.push_back(plot);
    grid->addWidget(plot, static_cast<int>(i % 3), static_cast<int>(i / 3));
  }
  QScrollArea* estimatesArea = scrolled(estimates);
  estimatesArea->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);  // the plots narrow, never scroll sideways
  rightTabs_->addTab(estimatesArea, tr("Estimates"));

  auto* results = new QWidget;
  auto* layout = new QVBoxLayout(results);
  resultsPane_ = new ResultsPane;
  layout->addWidget(resultsPane_, 2);
  auto* compare = new QPushButton(tr("Compare with a discrete calibration…"));
  connect(compare, &QPushButton::clicked, this, &MainWindow::compareWithDiscrete);
  layout->addWidget(compare, 0, Qt::AlignLeft);
  comparisonView_ = new QTableView;
  comparisonView_->setModel(comparisonModel_.get());
  widgets::setUpReadOnlyTable(*comparisonView_);
  layout->addWidget(comparisonView_, 1);
  // The comparison takes room only once there is one: the results get it until then.
  comparisonView_->hide();
  connect(comparisonModel_.get(), &QAbstractItemModel::modelReset, this,
          [this]() { comparisonView_->setVisible(comparisonModel_->rowCount() > 0); });
  rightTabs_->addTab(results, tr("Results"));
  findings_ = new FindingsPanel;
  rightTabs_->addTab(findings_, findings_->tabTitle());
  noise_ = new NoisePanel;
  rightTabs_->addTab(noise_, tr("Noise"));
  return right;
}

void MainWindow::makeActions() {
  struct Spec {
    Action which;
    QString text;
    QKeySequence keys;
    void (MainWindow::*slot)();
  };
  const std::vector<Spec> specs = {
      {Action::NewSession, tr("&New session"), QKeySequence::New, &MainWindow::newSession},
      {Action::Plan, tr("&Plan"), QKeySequence(Qt::CTRL | Qt::Key_P), &MainWindow::planSession},
      {Action::Start, tr("&Start"), QKeySequence(Qt::Key_F5), &MainWindow::startSession},
      {Action::Stop, tr("S&top"), QKeySequence(Qt::SHIFT | Qt::Key_F5), nullptr},
      {Action::Open, tr("&Open session…"), QKeySequence::Open, &MainWindow::openWithDialog},
      {Action::Export, tr("&Export report…"), QKeySequence(Qt::CTRL | Qt::Key_E), &MainWindow::exportResult},
      {Action::Quit, tr("&Quit"), QKeySequence::Quit, nullptr},
  };
  replanEachStep_ = new QAction(tr("&Re-plan after every step"), this);
  replanEachStep_->setCheckable(true);
  replanEachStep_->setChecked(settings_.value(QStringLiteral("session/replanEachStep"), false).toBool());
  replanEachStep_->setStatusTip(tr("Plan the rest again from the filter's covariance after every step, not only "
                                   "when the unit ends up on another face than planned"));
  showSetUp_ = new QAction(tr("Show the &set-up (spec, plan, source)"), this);
  showSetUp_->setCheckable(true);
  showSetUp_->setChecked(true);
  showSetUp_->setShortcut(QKeySequence(Qt::Key_F9));
  showSetUp_->setStatusTip(tr("The set-up folds away while a session runs and while its result shows"));
  connect(showSetUp_, &QAction::toggled, this, &MainWindow::updateActions);
  connect(replanEachStep_, &QAction::toggled, this, [this](bool on) {
    settings_.setValue(QStringLiteral("session/replanEachStep"), on);
    applyReplanPolicy();
  });
  QMenu* menu = menuBar()->addMenu(tr("&Session"));
  QToolBar* toolbar = addToolBar(tr("Session"));
  toolbar->setObjectName(QStringLiteral("sessionToolbar"));
  for (const Spec& s : specs) {
    auto* action = new QAction(s.text, this);
    action->setShortcut(s.keys);
    if (s.slot) connect(action, &QAction::triggered, this, s.slot);
    actions_.push_back(action);
    if (s.which == Action::Quit) {
      menu->addSeparator();
      menu->addAction(replanEachStep_);
      menu->addAction(showSetUp_);
      menu->addSeparator();
    }
    menu->addAction(action);
    if (s.which != Action::Quit) toolbar->addAction(action);
  }
  connect(action(Action::Stop), &QAction::triggered, this, &MainWindow::stopSession);
  connect(action(Action::Quit), &QAction::triggered, this, &QWidget::close);
  makeLanguageMenu();
  applyReplanPolicy();
}

void MainWindow::applyReplanPolicy() {
  ReplanPolicy policy;
  policy.wrongFace = true;
  policy.afterEachStep = replanEachStep_->isChecked();
  policy.extraTurns = true;
  policy.askBeforeExtraTurns = true;  // GuidancePanel's buttons
  controller_.setReplanPolicy(policy);
}

void MainWindow::makeLanguageMenu() {
  languageMenu_ = menuBar()->addMenu(tr("&Language"));
  auto* group = new QActionGroup(this);
  const QString chosen = chosenLanguage(settings_);
  for (const Language& language : availableLanguages()) {
    QAction* item = languageMenu_->addAction(language.nativeName);
    item->setCheckable(true);
    item->setChecked(language.locale == chosen);
    group->addAction(item);
    connect(item, &QAction::triggered, this, [this, locale = language.locale]() {
      if (locale == chosenLanguage(settings_)) return;
      chooseLanguage(settings_, locale);
      emit languageChosen();
    });
  }
}

QAction* MainWindow::action(Action which) const { return actions_[static_cast<std::size_t>(which)]; }

void MainWindow::showResultTab(int index) { rightTabs_->setCurrentIndex(index); }

QString MainWindow::shownFolder() const { return folderLabel_->toolTip(); }

QString MainWindow::statusFields() const {
  return rateLabel_->text() + QStringLiteral(" | ") + lostLabel_->text() + QStringLiteral(" | ") +
         healthLabel_->text();
}

void MainWindow::newSession() {
  controller_.newSession(specPanel_->spec());
  planModel_->clear();
  planPanel_->clear();
}

bool MainWindow::specIsValid() {
  const QStringList problems = specPanel_->problems();
  if (problems.isEmpty()) return true;
  showProblem(tr("cannot plan while the spec has a problem: %1").arg(problems.join(QStringLiteral("; "))));
  return false;
}

void MainWindow::planSession() { planFromPanel(); }

bool MainWindow::planFromPanel() {
  if (controller_.session().isRunning() || !specIsValid()) return false;
  problemBar_->clear();  // a later success: the plan's own problem, if any, follows
  const SensorSpec spec = specPanel_->spec();
  controller_.newSession(spec);
  // What a plan needs of the spec beyond its validity: marked at the fields, named by them.
  QStringList problems;
  for (const std::string& p : planningProblems(spec)) problems << QString::fromStdString(p);
  if (!problems.isEmpty()) {
    specPanel_->showUseProblems(problems);
    showProblem(tr("cannot plan: %1").arg(problems.join(QStringLiteral("; "))));
    return false;
  }
  return controller_.plan();
}

void MainWindow::startSession() {
  if (controller_.session().isRunning()) return;
  const SourceChoice choice = sourcePanel_->choice();
  // A recorded log needs no plan: the session follows its own path.
  if (choice.kind == SourceChoice::Kind::Replay) {
    if (!specIsValid()) return;
    problemBar_->clear();
    const SensorSpec spec = specPanel_->spec();
    controller_.newSession(spec);
    io::ImuLog log;
    try {
      std::string topic;
      if (!chooseBagTopic(choice.logPath, topic)) return;
      log = io::readImuLogFile(choice.logPath.toStdString(), spec, topic);
    } catch (const io::InputError& error) {
      showProblem(tr("cannot replay: %1. Load the spec that goes with this log (Spec › Load…), or import the log "
                     "(Source › Import…) to say what its columns, units and rate are.")
                      .arg(QString::fromStdString(error.what())));
      return;
    }
    logWarnings_ = log.warnings;
    controller_.startReplay(std::move(log.samples), log.sampleRate, choice.speed, QFileInfo(choice.logPath).fileName());
    return;
  }
  if (!controller_.session().plan() && !planFromPanel()) return;
  problemBar_->clear();
  logWarnings_.clear();
  const SensorSpec& spec = controller_.session().spec();
  switch (choice.kind) {
    case SourceChoice::Kind::Simulated: controller_.startSimulated(choice.seed, choice.speed); break;
    case SourceChoice::Kind::Serial:
      controller_.start(std::make_unique<SerialSource>(choice.port, choice.baud, spec), std::nullopt);
      break;
    case SourceChoice::Kind::Replay: break;
  }
}

bool MainWindow::chooseBagTopic(const QString& path, std::string& topic) {
  const std::vector<io::BagTopic> topics = io::imuLogTopics(path.toStdString());
  if (topics.size() < 2) return true;  // a CSV log, or a bag's one topic, or none: the reader says so
  QStringList names;
  for (const io::BagTopic& t : topics) names << QString::fromStdString(t.name);
  bool chosen = false;
  const QString name = QInputDialog::getItem(this, tr("Replay a ROS bag"),
                                             tr("The %1 topic to replay:").arg(QString::fromStdString(topics.front().type)),
                                             names, 0, false, &chosen);
  topic = name.toStdString();
  return chosen;
}

bool MainWindow::importLog(const QString& path, const ImportDecision& decide) {
  if (controller_.session().isRunning()) return false;
  widgets::LogImportDialog dialog(path, specPanel_->spec(), this);
  const bool accepted = decide ? decide(dialog) : dialog.exec() == QDialog::Accepted;
  if (!accepted || !dialog.reads()) return false;
  const SensorSpec spec = dialog.spec();
  specPanel_->setSpec(spec);  // the preset box says "custom"
  problemBar_->clear();
  controller_.newSession(spec);
  SourceChoice choice = sourcePanel_->choice();
  choice.kind = SourceChoice::Kind::Replay;
  choice.logPath = path;
  sourcePanel_->setChoice(choice);
  return true;
}

bool MainWindow::calibrateAgainWith(const std::vector<SpecChange>& changes) {
  if (controller_.session().isRunning() || controller_.status().filterRunning) return false;
  SensorSpec spec;
  try {
    spec = withChanges(controller_.session().spec(), changes);
  } catch (const io::InputError& error) {
    showProblem(tr("cannot make the change: %1").arg(QString::fromStdString(error.what())));
    return false;
  }
  specPanel_->setSpec(spec);
  problemBar_->clear();
  return controller_.recalibrate(spec);
}

bool MainWindow::setUpPanelsShown() const { return !left_->isHidden(); }

bool MainWindow::openSession(const QString& folder) {
  if (!controller_.openSaved(folder, sourcePanel_->choice().speed)) return false;
  specPanel_->setSpec(controller_.session().spec());
  return true;
}

void MainWindow::openWithDialog() {
  const QString folder = QFileDialog::getExistingDirectory(
      this, tr("Open a saved session"), settings_.value(QStringLiteral("session/lastFolder")).toString());
  if (folder.isEmpty()) return;
  settings_.setValue(QStringLiteral("session/lastFolder"), folder);
  openSession(folder);
}

void MainWindow::exportResult() {
  if (!controller_.result()) {
    showProblem(tr("no result to export yet"));
    return;
  }
  // The session's folder and a name that says what and when; else where the last went.
  const QString folder = !controller_.folder().isEmpty()
                             ? controller_.folder()
                             : settings_.value(QStringLiteral("export/lastFolder")).toString();
  const QString name = QStringLiteral("imucal-report-%1.pdf")
                           .arg(QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmm")));
  const QStringList filters = QStringList{tr("PDF report (*.pdf)"), tr("Result file (*.json)")} +
                              calibrationExportFilters();
  QString filter;
  const QString path = QFileDialog::getSaveFileName(this, tr("Export the session"), QDir(folder).filePath(name),
                                                    filters.join(QStringLiteral(";;")), &filter);
  if (!path.isEmpty()) settings_.setValue(QStringLiteral("export/lastFolder"), QFileInfo(path).absolutePath());
  if (!path.isEmpty()) exportTo(path, calibrationExportFormat(filter));
}

bool MainWindow::exportTo(const QString& path, std::optional<io::ExportFormat> format) {
  if (!controller_.result()) {
    showProblem(tr("no result to export yet"));
    return false;
  }
  try {
    if (format)
      writeCalibrationExport(*controller_.result(), *format, path,
                             sessionFile(controller_.folder(), session_files::kResult));
    else if (path.endsWith(QLatin1String(".json"), Qt::CaseInsensitive))
      io::writeCalibrationResult(path.toStdString(), *controller_.result(), controller_.session().spec(),
                                 sessionFile(controller_.folder(), session_files::kLog).toStdString());
    else
      writeSessionReport(controller_, discrete_, path);
    problemBar_->clear();
    statusBar()->showMessage(tr("written to %1").arg(path), kSuccessMessageMs);
    return true;
  } catch (const io::InputError& error) {
    showProblem(tr("cannot export: %1").arg(QString::fromStdString(error.what())));
    return false;
  }
}

void MainWindow::compareWithDiscrete() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Discrete calibration (imucal sixpos)"), QString(),
                                                    tr("Result files (*.json)"));
  if (!path.isEmpty()) compareWith(path);
}

bool MainWindow::compareWith(const QString& discretePath) {
  if (!controller_.result()) {
    showProblem(tr("run a session first: there is no system-level result to compare"));
    return false;
  }
  try {
    discrete_ = report::readDiscreteInput(discretePath.toStdString());
    const CalibrationSnapshot& final = controller_.result()->run.final;
    const TermEstimates system{final.estimate, final.sigma};
    comparisonModel_->setRows(compareCalibrations(system, discrete_->terms, controller_.truth()));
    return true;
  } catch (const io::InputError& error) {
    showProblem(tr("cannot compare: %1").arg(QString::fromStdString(error.what())));
    return false;
  }
}

void MainWindow::showFolder() {
  const QString folder = controller_.folder();
  folderLabel_->setText(folder.isEmpty() ? QString()
                                         : tr("folder: <a href=\"%1\">%2</a>")
                                               .arg(QUrl::fromLocalFile(folder).toString(),
                                                    QDir(folder).dirName().toHtmlEscaped()));
  folderLabel_->setToolTip(QDir::toNativeSeparators(folder));
}

void MainWindow::onStateChanged(SessionState state) {
  const Session& session = controller_.session();
  // The set-up shows while the session is set up, and folds away from its start until
  // the next set-up (F9 shows it meanwhile).
  const bool settingUp = state == SessionState::SetUp || state == SessionState::Planned;
  if (settingUp || state == SessionState::InitialStill) showSetUp_->setChecked(settingUp);
  if (state == SessionState::InitialStill) showFolder();
  if (state == SessionState::Planned && session.plan()) showPlan();
  if (state == SessionState::SetUp) {
    planModel_->clear();
    observabilityPlot_->clearPrediction();
  }
  if (state == SessionState::InitialStill) {
    observabilityPlot_->setTarget(session.spec().plan.targetObservability);
    observabilityPlot_->setTermTargets(PlanTarget(session.spec()).degree());
    for (widgets::EstimatePlot* plot : estimatePlots_) {
      if (controller_.truth())
        plot->setTruth(*controller_.truth());
      else
        plot->clearTruth();
    }
  }
  updateActions();
}

void MainWindow::showPlan() {
  const Session& session = controller_.session();
  planModel_->setPlan(*session.plan());
  planPanel_->showPlan(*session.plan(), session.spec(), session.logPath().has_value());
  resultsPane_->setPlan(*session.plan(), session.spec());
  if (controller_.logAnalysis()) {
    // A log's path: its analysis, in the log's own time.
    predicted_ = controller_.logAnalysis()->curve;
    predictionAligned_ = true;
  } else {
    predicted_ = predictedObservability(session.plan()->sequence, session.spec());
    predictionAligned_ = false;
  }
  observabilityPlot_->setPrediction(predicted_.times, predicted_.degrees);
}

void MainWindow::updateActions() {
  // Busy also while the filter finishes a stopped session's partial result.
  const bool running = controller_.session().isRunning() || controller_.status().filterRunning;
  action(Action::NewSession)->setEnabled(!running);
  action(Action::Plan)->setEnabled(!running);
  action(Action::Start)->setEnabled(!running);
  action(Action::Stop)->setEnabled(running || controller_.session().state() == SessionState::Finishing);
  action(Action::Open)->setEnabled(!running);
  action(Action::Export)->setEnabled(controller_.result().has_value());
  specPanel_->setEnabled(!running);
  sourcePanel_->setEnabled(!running);
  planPanel_->setEnabled(!running);
  // The set-up folds away while a session runs: the cube the operator follows gets the room.
  left_->setVisible(!running && showSetUp_->isChecked());
  showSetUp_->setEnabled(!running);
  findings_->setActionsEnabled(!running);
  languageMenu_->setEnabled(!running);  // a new language means a new window
}

void MainWindow::onStatus(const SessionStatus& status) {
  updateActions();
  rateLabel_->setText(tr("rate %1").arg(sampleRateText(status)));
  lostLabel_->setText(lostText(status));
  showHealth(status);
  if (!controller_.result()) showFindings();
  // Quitting with the partial result kept: once it is written, the window closes.
  if (quitWhenResult_ && !controller_.session().isRunning() && !status.filterRunning)
    QTimer::singleShot(0, this, &QWidget::close);
}

void MainWindow::showHealth(const SessionStatus& status) {
  // Once there is a result, its verdict: the live filter's last words are superseded.
  if (controller_.result()) {
    healthLabel_->setText(tr("result: %1").arg(resultsPane_->verdictHeadline()));
    healthLabel_->setToolTip(resultsPane_->verdict());
  } else {
    healthLabel_->setText(widgets::withFieldNames(healthText(status)));
    healthLabel_->setToolTip(QString());
  }
}

void MainWindow::showFindings() {
  std::vector<Finding> findings = logFindings(logWarnings_);
  const std::vector<Finding> run = controller_.result()
                                       ? findingsOf(*controller_.result(),
                                                    controller_.samples().empty() ? 0.0
                                                                                  : controller_.samples().front().t)
                                       : liveFindings(controller_.status().health.events);
  findings.insert(findings.end(), run.begin(), run.end());
  findings_->setFindings(std::move(findings));
  rightTabs_->setTabText(rightTabs_->indexOf(findings_), findings_->tabTitle());
}

void MainWindow::onResult(const UnitCalibration& calibration) {
  const CalibrationRun& run = calibration.run;
  buffer_.clear();  // the plots show the final pass
  buffer_.append(run.history);
  resultsPane_->showResult(calibration, controller_.truth(), controller_.resultIsPartial());
  showNoise();  // the user's figures beside what the still shows
  showHealth(controller_.status());
  showFindings();
  rightTabs_->setCurrentIndex(2);
  if (run.failed) showProblem(tr("the filter diverged: the estimates are those before it did"));
  if (!run.failed) {
    try {
      writeFolderReport(controller_);
    } catch (const io::InputError& error) {
      showProblem(tr("cannot write the report: %1").arg(QString::fromStdString(error.what())));
    }
  }
  updateActions();
}

void MainWindow::showNoise() {
  if (const std::optional<StillPeriodNoise> noise = sessionNoise(controller_))
    noise_->showStill(*noise, controller_.session().spec());
  else
    noise_->clear();
}

void MainWindow::setRotationTimes(const std::vector<double>& times) {
  observabilityPlot_->setRotationTimes(times);
  for (widgets::EstimatePlot* plot : estimatePlots_) plot->setRotationTimes(times);
}

void MainWindow::showProblem(const QString& message) { problemBar_->showProblem(widgets::withFieldNames(message)); }

QString MainWindow::problem() const { return problemBar_->message(); }

void MainWindow::saveSettings() {
  settings_.setValue(QStringLiteral("window/geometry"), saveGeometry());
  settings_.setValue(QStringLiteral("window/state"), saveState());
  settings_.setValue(QStringLiteral("window/splitter"), splitter_->saveState());
  settings_.setValue(QStringLiteral("spec"), io::sensorSpecToJson(specPanel_->spec()));
  sourcePanel_->save(settings_);
}

void MainWindow::stopSession() {
  if (!controller_.session().isRunning()) {
    controller_.stop();  // finishing: the full result is not waited for
    return;
  }
  if (!confirm_(tr("Stop the running session? The filter finishes on the samples so far, and its result is "
                   "kept in the session folder, marked partial.")))
    return;
  controller_.stopWithPartialResult();
}

void MainWindow::closeEvent(QCloseEvent* event) {
  const bool busy = controller_.session().isRunning() || controller_.status().filterRunning;
  if (busy && !quitWhenResult_) {
    // Stop and keep what the session has, end it without a result, or go on.
    const QuitAnswer answer =
        askQuit_(controller_.session().isRunning()
                     ? tr("A session is running. Stop it and keep the partial result (the filter finishes on the "
                          "samples so far, then the window closes), or quit without a result?")
                     : tr("The filter is finishing a result. Wait for it and keep it, or quit without it?"));
    if (answer == QuitAnswer::Cancel) {
      event->ignore();
      return;
    }
    if (answer == QuitAnswer::KeepPartial) {
      quitWhenResult_ = true;
      if (controller_.session().isRunning()) controller_.stopWithPartialResult();
      event->ignore();  // onResult closes the window once the result is written
      return;
    }
  }
  if (busy && quitWhenResult_) {
    event->ignore();  // still finishing the result that was asked for
    return;
  }
  saveSettings();
  controller_.stop();
  event->accept();
}

}  // namespace imucal::workbench
