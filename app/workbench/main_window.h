#pragma once
// The workbench's main window (DESIGN.md section 10): the spec, plan and source on the
// left, the cube and what to do now in the middle, the live plots and the results on
// the right; a toolbar and menus for the workflow (new session, plan, start, stop, open
// a saved session, export the result) with keyboard shortcuts; the sample rate, the
// samples lost and the filter's health in the status bar; problems in a bar above the
// panels until dismissed or a later success. Layout, source and spec are kept between runs in QSettings.

#include <QMainWindow>
#include <functional>
#include <memory>
#include <optional>

#include "imucal/filter/covariance_analysis.h"
#include "imucal/widgets/snapshot_buffer.h"
#include "report/report_input.h"
#include "workbench/session_controller.h"

class QAction;
class QLabel;
class QSettings;
class QSplitter;
class QTabWidget;
class QTableView;

namespace imucal::widgets {
class ComparisonTableModel;
class EstimatePlot;
class ObservabilityPlot;
class PlanTableModel;
class SpecPanel;
}  // namespace imucal::widgets

namespace imucal::workbench {

class GuidancePanel;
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
  /// Writes the finished session: a PDF report (".pdf") or the result file (".json").
  bool exportTo(const QString& path);
  /// Reads a discrete result (`imucal sixpos`) and compares it with the session's.
  bool compareWith(const QString& discretePath);
  /// Asks the user a yes/no question before a running session is ended (quit, stop);
  /// a message box unless replaced (tests).
  using Confirmation = std::function<bool(const QString& question)>;
  void setConfirmation(Confirmation confirm) { confirm_ = std::move(confirm); }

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
  void showProblem(const QString& message);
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
  widgets::ObservabilityPlot* observabilityPlot_ = nullptr;
  ResultsPane* resultsPane_ = nullptr;
  std::vector<widgets::EstimatePlot*> estimatePlots_;
  QTabWidget* rightTabs_ = nullptr;
  QTableView* comparisonView_ = nullptr;
  QSplitter* splitter_ = nullptr;
  bool splitterRestored_ = false;
  ObservabilityCurve predicted_;    ///< the plan's, from its time 0
  bool predictionAligned_ = false;  ///< shifted to the session's first sample  ///< the panels' widths came from the settings, or were shared out
  QLabel* stageLabel_ = nullptr;  ///< what the plots show: the live filter's stage, the final pass
  QLabel* folderLabel_ = nullptr;
  QLabel* rateLabel_ = nullptr;
  QLabel* lostLabel_ = nullptr;
  QLabel* healthLabel_ = nullptr;
  std::vector<QAction*> actions_;
  QMenu* languageMenu_ = nullptr;
  QAction* replanEachStep_ = nullptr;  ///< checkable: re-plan after every step
  std::optional<report::DiscreteInput> discrete_;  ///< loaded for the comparison
};

}  // namespace imucal::workbench
