#pragma once
// The workbench's main window (DESIGN.md section 10): the spec, plan and source on the
// left (folded away while a session runs, so that the cube has the room), the cube and
// what to do now in the middle, the live plots, the results and the findings on the
// right; a toolbar and menus for the workflow (new session, plan, start, stop, open a
// saved session, export the result) with keyboard shortcuts; the sample rate, the
// samples lost and the filter's health in the status bar, the result's verdict once
// there is one; problems in a bar above the panels until dismissed or a later success.
// A log is replayed without a plan, along its own path (DESIGN.md section 13, rule 3).
// Layout, source, spec, plan method and session folder are kept between runs in QSettings.

#include <QMainWindow>
#include <functional>
#include <memory>
#include <optional>

#include "imucal/filter/covariance_analysis.h"
#include "imucal/io/calibration_export.h"
#include "imucal/widgets/snapshot_buffer.h"
#include "report/report_input.h"
#include "workbench/findings.h"
#include "workbench/noise_panel.h"
#include "workbench/session_controller.h"

class QAction;
class QLabel;
class QSettings;
class QSplitter;
class QTabWidget;
class QTableView;

namespace imucal::widgets {
class ComparisonTableModel;
class LogImportDialog;
class EstimatePlot;
class ObservabilityPlot;
class PlanTableModel;
class SpecPanel;
}  // namespace imucal::widgets

namespace imucal::workbench {

class FindingsPanel;
class GuidancePanel;
class PlanPanel;
class ProblemBar;
class ResultsPane;
class SourcePanel;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  enum class Action { NewSession, Plan, Start, Stop, Open, Export, Quit };

  /// `settings` must outlive the window; it is read here and written on close.
  explicit MainWindow(QSettings& settings, QWidget* parent = nullptr);
  ~MainWindow() override;

  SessionController& controller() { return controller_; }
  SourcePanel& sourcePanel() { return *sourcePanel_; }
  GuidancePanel& guidancePanel() { return *guidance_; }
  QAction* action(Action which) const;
  /// Shows one of the right-hand tabs: 0 observability, 1 estimates, 2 results.
  void showResultTab(int index);
  /// The session folder the status bar links to (native separators); empty when none.
  QString shownFolder() const;
  /// The texts of the status bar's permanent fields: rate, lost, filter.
  QString statusFields() const;

  /// Opens a saved session folder and replays it at the source panel's speed.
  bool openSession(const QString& folder);
  /// Writes the finished session: a PDF report (".pdf") or the result file (".json"), or
  /// with `format` its calibration in another software's files (calibration_export_files.h).
  bool exportTo(const QString& path, std::optional<io::ExportFormat> format = std::nullopt);
  /// Reads a discrete result (`imucal sixpos`) and compares it with the session's.
  bool compareWith(const QString& discretePath);
  /// Asks the user a yes/no question before a running session is stopped; a message
  /// box unless replaced (tests).
  using Confirmation = std::function<bool(const QString& question)>;
  void setConfirmation(Confirmation confirm) { confirm_ = std::move(confirm); }
  /// What the user answers when quitting while a session runs.
  enum class QuitAnswer { KeepPartial, Discard, Cancel };
  using QuitQuestion = std::function<QuitAnswer(const QString& question)>;
  void setQuitQuestion(QuitQuestion ask) { askQuit_ = std::move(ask); }
  /// Imports the log at `path` (LogImportDialog); `decide` stands in for the user in
  /// tests (it gets the dialog and returns whether to accept), a modal dialog otherwise.
  using ImportDecision = std::function<bool(widgets::LogImportDialog& dialog)>;
  bool importLog(const QString& path, const ImportDecision& decide = {});
  /// Calibrates the last session's samples again with the spec changed (the Findings
  /// tab's button).
  bool calibrateAgainWith(const std::vector<SpecChange>& changes);

  widgets::SpecPanel& specPanel() const { return *specPanel_; }
  FindingsPanel& findingsPanel() const { return *findings_; }
  NoisePanel& noisePanel() const { return *noise_; }
  PlanPanel& planPanel() const { return *planPanel_; }
  /// Whether the left panels (spec, plan, source) show now.
  bool setUpPanelsShown() const;

  /// The problem message shown above the panels; empty when there is none.
  QString problem() const;
  /// Writes the layout, source and spec to the settings (also done on close).
  void saveSettings();

 signals:
  /// The user chose another language in the Language menu (already in the settings);
  /// the application shows it in a new window (main.cpp).
  void languageChosen();

 protected:
  void closeEvent(QCloseEvent* event) override;
  void showEvent(QShowEvent* event) override;

 private:
  QWidget* makeLeft();
  QWidget* makeRight();
  void makeActions();
  void newSession();
  void planSession();
  /// Plans from the panel's spec; not while one of its fields is invalid (says which).
  bool planFromPanel();
  bool specIsValid();
  void startSession();
  /// The topic of the ROS 1 or ROS 2 bag at `path` to replay, asked of the user where
  /// the bag has several Imu topics (empty otherwise); false where the user cancels.
  bool chooseBagTopic(const QString& path, std::string& topic);
  /// Stops the running session, once the user confirms, keeping a partial result; a
  /// finishing one at once, without its result.
  void stopSession();
  /// The session folder in the status bar, a link that opens it.
  void showFolder();
  /// On the first run (nothing saved): most of the screen.
  void fitScreen();

  void openWithDialog();
  void exportResult();
  void compareWithDiscrete();
  void onStateChanged(SessionState state);
  /// The session's plan in the plan table, the results and the predicted curve.
  void showPlan();
  /// The re-planning of the sessions started from now on (Session menu).
  void applyReplanPolicy();
  void onStatus(const SessionStatus& status);
  void onResult(const UnitCalibration& calibration);
  /// Shows a problem, the spec's keys in it named by their fields.
  void showProblem(const QString& message);
  /// The Noise tab from the session's samples (its first still period).
  void showNoise();
  /// The filter's health in the status bar, or once there is a result its verdict.
  void showHealth(const SessionStatus& status);
  /// The findings of the moment: the log reader's, then the live filter's or the result's.
  void showFindings();
  void onQuitRequested(QCloseEvent* event);
  /// The rotation markers of every plot.
  void setRotationTimes(const std::vector<double>& times);
  void updateActions();
  void makeLanguageMenu();

  QSettings& settings_;
  SessionController controller_;
  widgets::SnapshotBuffer buffer_;
  std::unique_ptr<widgets::PlanTableModel> planModel_;
  std::unique_ptr<widgets::ComparisonTableModel> comparisonModel_;
  widgets::SpecPanel* specPanel_ = nullptr;
  SourcePanel* sourcePanel_ = nullptr;
  GuidancePanel* guidance_ = nullptr;
  ProblemBar* problemBar_ = nullptr;
  Confirmation confirm_;
  QuitQuestion askQuit_;
  bool quitWhenResult_ = false;  ///< quit once the partial result is written
  PlanPanel* planPanel_ = nullptr;
  FindingsPanel* findings_ = nullptr;
  NoisePanel* noise_ = nullptr;
  QWidget* left_ = nullptr;
  std::vector<std::string> logWarnings_;  ///< the replayed log reader's
  widgets::ObservabilityPlot* observabilityPlot_ = nullptr;
  ResultsPane* resultsPane_ = nullptr;
  std::vector<widgets::EstimatePlot*> estimatePlots_;
  QTabWidget* rightTabs_ = nullptr;
  QTableView* comparisonView_ = nullptr;
  QSplitter* splitter_ = nullptr;
  bool splitterRestored_ = false;
  ObservabilityCurve predicted_;    ///< the plan's, from its time 0
  bool predictionAligned_ = false;  ///< shifted to the session's first sample
  QLabel* stageLabel_ = nullptr;  ///< what the plots show: the live filter's stage, the final pass
  QLabel* folderLabel_ = nullptr;
  QLabel* rateLabel_ = nullptr;
  QLabel* lostLabel_ = nullptr;
  QLabel* healthLabel_ = nullptr;
  std::vector<QAction*> actions_;
  QMenu* languageMenu_ = nullptr;
  QAction* replanEachStep_ = nullptr;  ///< checkable: re-plan after every step
  QAction* showSetUp_ = nullptr;       ///< checkable: the left panels show
  std::optional<report::DiscreteInput> discrete_;  ///< loaded for the comparison
};

}  // namespace imucal::workbench
