#pragma once
// The sensor spec panel (DESIGN.md sections 9, 10): the numbers of a spec, grouped
// (gyroscope, accelerometer, hand motion, sampling, site, filter, plan), each with its
// display unit; the model options (DESIGN.md section 13) typed as "auto", "off" or a
// number, the noise from the log chosen auto or off, the fixed centre a check box;
// presets (the box says "custom" for a spec that is none of them); loading and saving
// spec files. What is wrong shows right under its field, over the rows below it rather
// than pushing them down (the field under the cursor stays where it was), and a summary
// above the fields names them; the fields scroll under the header and the summary,
// which stay in sight.
//
// The panel knows nothing of the app. It emits specChanged for every edit that leaves
// a valid spec, and for a preset chosen or a file loaded; setSpec() does not emit.
// Parts of the spec it does not show (raw counts, the simulated hand, the simulation
// section, log columns) pass through edits unchanged.

#include <QMetaType>
#include <QString>
#include <QStringList>
#include <QWidget>
#include <string_view>
#include <vector>

#include "imucal/model/sensor_spec.h"
#include "imucal/widgets/presets.h"
#include "imucal/widgets/spec_fields.h"

class QBoxLayout;
class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QScrollArea;

namespace imucal::widgets {

class SpecPanel : public QWidget {
  Q_OBJECT

 public:
  explicit SpecPanel(QWidget* parent = nullptr);
  ~SpecPanel() override;

  /// Shows `spec` and the problems validateSpec() finds in it; does not emit.
  void setSpec(const SensorSpec& spec);
  /// The spec last set, loaded, chosen as a preset or validly edited.
  const SensorSpec& spec() const { return spec_; }

  /// Reads a spec file and emits specChanged. When the file does not read, shows the
  /// reader's "file:line: field: reason", keeps the current spec and returns false.
  bool loadFile(const QString& path);
  /// Takes the pending edits, then writes the spec file atomically. Returns false, and
  /// says why, when an edit is invalid or the file cannot be written.
  bool saveFile(const QString& path);

  /// The messages shown now, one per problem ("Gyroscope › Angle random walk
  /// (gyro.arw_deg_sqrt_h): must not be negative"); empty when the spec is valid.
  QStringList problems() const;
  /// Problems the spec has for a use beyond its own validity, "key: reason" each (a plan:
  /// planningProblems), shown and summed up as the panel's own are, until the spec changes.
  void showUseProblems(const QStringList& problems);
  /// The preset box's text: the preset the spec is, or "custom".
  QString presetText() const;

  /// As tall as every field needs, though the fields scroll when the panel is shorter.
  QSize sizeHint() const override;

 protected:
  void resizeEvent(QResizeEvent* event) override;
  void showEvent(QShowEvent* event) override;

 signals:
  void specChanged(const imucal::SensorSpec& spec);

 private:
  /// The line edit of one field, the label of its problem under it, and the text it
  /// was last given (by setSpec or a valid edit): only fields whose text differs are
  /// read back, so the others keep their SI value bit for bit.
  struct Editor {
    const SpecField* field;
    QLineEdit* edit;
    QLabel* problem;
    QString shownText;
  };
  /// The editor of a Choice (a combo box) or a Check (a check box) field: it takes its
  /// value when changed and has no problem of its own.
  struct Toggle {
    const SpecField* field;
    QComboBox* choice;
    QCheckBox* check;
  };
  /// A message, the reason it gives, and the editors it is about (marked), if any.
  struct Problem {
    QString message;
    QString reason;
    std::vector<Editor*> editors;
  };

  QWidget* makeHeader();
  /// A group box of the group's fields; adds its labels to `labels`.
  QWidget* makeGroup(SpecGroup group, std::vector<QLabel*>& labels);
  QWidget* makeFieldEditor(const SpecField& field);
  QWidget* makeChoice(const SpecField& field);
  QCheckBox* makeCheck(const SpecField& field);
  /// What a line edit shows for its field's value in `spec`.
  QString editorText(const SpecField& field, const SensorSpec& spec) const;
  /// Reads one edited line edit into `candidate`; the reason when it does not read.
  QString readEditor(const Editor& editor, SensorSpec& candidate, bool& changed) const;
  /// The range of the spec file (io::specLimit) for an edited value that validateSpec
  /// accepts but the reader would refuse; empty when within it.
  QString limitReason(const SpecField& field, const SensorSpec& candidate) const;
  /// A unit turned about a fixed centre is not carried: checking the box puts the carry
  /// at 0 and locks it; unchecking gives a hand's carry (kHandCarry) where it was 0.
  void followFixedCentre(bool fixedCentre);
  Editor* editorOf(std::string_view key);

  /// Reads the edited fields into a copy of the spec; takes it (and emits when a value
  /// changed) if it is valid; shows the problems otherwise. True when valid.
  bool applyEdits();
  std::vector<Problem> problemsOf(const std::vector<SpecProblem>& found,
                                  const std::vector<Editor*>& edited);
  /// "Gyroscope › Bias (1σ)"
  QString fieldName(const SpecField& field) const;
  QString messageFor(const SpecField* field, std::string_view key, const QString& reason) const;
  /// Shows the problems: marks their editors with the reason under each (unmarks the
  /// others) and sums them up above the fields.
  void showProblems(const std::vector<Problem>& problems);
  void showSummary();
  /// Puts each shown problem label right under its editor (they are in no layout).
  void placeProblemLabels();
  /// The preset box on the preset the spec is, or on "custom".
  void showPreset();
  void choosePreset(int index);
  void loadWithDialog();
  void saveWithDialog();

  SensorSpec spec_;
  std::vector<Preset> presets_;
  std::vector<Editor> editors_;
  std::vector<Toggle> toggles_;
  std::vector<Problem> problems_;
  QLineEdit* nameEdit_ = nullptr;
  QComboBox* presetBox_ = nullptr;
  QLabel* summaryLabel_ = nullptr;
  QScrollArea* fieldsArea_ = nullptr;
  QBoxLayout* columns_ = nullptr;  ///< the groups in two columns, or one when narrow
  int twoColumnWidth_ = 0;         ///< px the fields need in two columns
};

}  // namespace imucal::widgets

Q_DECLARE_METATYPE(imucal::SensorSpec)
