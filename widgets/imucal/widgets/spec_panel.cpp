#include "imucal/widgets/spec_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QFileDialog>
#include <QFontMetrics>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalBlocker>
#include <QStyle>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <optional>

#include "imucal/io/input_error.h"
#include "imucal/io/sensor_spec_json.h"
#include "imucal/io/spec_limits.h"
#include "imucal/widgets/display_text.h"

namespace imucal::widgets {

namespace {

/// Dynamic property of an editor whose value is wrong; the style sheet colours it.
const char* const kProblemProperty = "specProblem";
/// Dynamic property of the label under an editor that says what is wrong.
const char* const kReasonProperty = "specProblemReason";
/// The size of a field's problem text against the panel's.
constexpr double kReasonFontScale = 0.9;

QString qs(std::string_view text) {
  return QString::fromUtf8(text.data(), static_cast<int>(text.size()));
}

/// A typed number in the panel's locale; the C locale's decimal point is accepted too.
std::optional<double> parseNumber(const QString& text, const QLocale& locale) {
  bool ok = false;
  double value = locale.toDouble(text, &ok);
  if (!ok) value = QLocale::c().toDouble(text, &ok);
  if (!ok || !std::isfinite(value)) return std::nullopt;
  return value;
}

/// A number as the panel writes it: every digit it needs, no exponent, no grouping.
QString numberText(double value, const QLocale& locale) {
  return withoutGroupSeparator(locale).toString(value, 'f', QLocale::FloatingPointShortest);
}

/// The width of the widest unit, so that the editors of a group line up.
int unitColumnWidth(const QFontMetrics& metrics) {
  int width = 0;
  for (const SpecField& field : specFields())
    width = std::max(width, metrics.horizontalAdvance(unitText(field.unit)));
  return width + metrics.averageCharWidth();
}

constexpr int kPresetNameChars = 16;  ///< the preset box's width, in characters

/// The tooltip of a field: its key, and its note.
QString fieldTip(const SpecField& field) {
  QString tip = qs(field.key);
  if (field.note) tip += QStringLiteral("\n") % SpecPanel::tr(field.note);
  return tip;
}

void markProblem(QLineEdit* edit, bool problem) {
  if (edit->property(kProblemProperty).toBool() == problem) return;
  edit->setProperty(kProblemProperty, problem);
  edit->style()->unpolish(edit);
  edit->style()->polish(edit);
}

}  // namespace

SpecPanel::SpecPanel(QWidget* parent) : QWidget(parent), presets_(builtInPresets()) {
  qRegisterMetaType<SensorSpec>();
  setStyleSheet(QStringLiteral("QLineEdit[%1=\"true\"] { background-color: #ffd5d5; border: 1px solid #b00000; }"
                               "QLabel[%2=\"true\"] { color: #b00000; background-color: #fff4f4; "
                               "border: 1px solid #e0a0a0; padding: 1px 3px; }")
                    .arg(QLatin1String(kProblemProperty), QLatin1String(kReasonProperty)));

  columns_ = new QBoxLayout(QBoxLayout::LeftToRight);
  auto* columns = columns_;
  const std::vector<std::vector<SpecGroup>> groupsByColumn = {
      {SpecGroup::Gyro, SpecGroup::Accel, SpecGroup::HandMotion},
      {SpecGroup::Sampling, SpecGroup::Site, SpecGroup::Filter, SpecGroup::Plan}};
  for (const std::vector<SpecGroup>& groups : groupsByColumn) {
    auto* column = new QVBoxLayout;
    std::vector<QLabel*> labels;
    for (SpecGroup group : groups) column->addWidget(makeGroup(group, labels));
    column->addStretch(1);
    columns->addLayout(column);
    // The same label width in every group of a column lines their editors up.
    int width = 0;
    for (const QLabel* label : labels) width = std::max(width, label->sizeHint().width());
    for (QLabel* label : labels) label->setMinimumWidth(width);
  }

  summaryLabel_ = new QLabel;
  summaryLabel_->setObjectName(QStringLiteral("problemSummary"));
  summaryLabel_->setWordWrap(true);
  summaryLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  // The fields scroll under the header and the summary, never sideways.
  auto* fields = new QWidget;
  fields->setLayout(columns);
  fieldsArea_ = new QScrollArea;
  fieldsArea_->setWidget(fields);
  fieldsArea_->setWidgetResizable(true);
  fieldsArea_->setFrameShape(QFrame::NoFrame);
  fieldsArea_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  // Two columns of groups where they fit, else one (resizeEvent): the panel is no wider
  // than one column needs, so that the window fits a 1366 px screen.
  twoColumnWidth_ = fields->minimumSizeHint().width();
  // The problem labels float over the fields, in no layout.
  for (Editor& e : editors_) e.problem->setParent(fields);
  columns_->setDirection(QBoxLayout::TopToBottom);
  fieldsArea_->setMinimumWidth(fields->minimumSizeHint().width() +
                               fieldsArea_->verticalScrollBar()->sizeHint().width());

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(makeHeader());
  layout->addWidget(summaryLabel_);
  layout->addWidget(fieldsArea_, 1);

  setSpec(presets_.empty() ? SensorSpec::defaults() : presets_.front().spec);
}

SpecPanel::~SpecPanel() {
  // QWidget's destructor hides the editors, and the one with focus then reports
  // editingFinished: it must not reach the members destroyed before.
  for (const Editor& e : editors_) e.edit->disconnect(this);
  nameEdit_->disconnect(this);
}

QWidget* SpecPanel::makeHeader() {
  auto* header = new QWidget;
  auto* form = new QFormLayout(header);
  form->setContentsMargins(0, 0, 0, 0);

  nameEdit_ = new QLineEdit;
  nameEdit_->setObjectName(QStringLiteral("name"));
  connect(nameEdit_, &QLineEdit::editingFinished, this, [this] { applyEdits(); });
  form->addRow(tr("Name"), nameEdit_);

  auto* presetRow = new QHBoxLayout;
  presetBox_ = new QComboBox;
  // A long preset name must not set the panel's width (the popup still shows it whole).
  presetBox_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  presetBox_->setMinimumContentsLength(kPresetNameChars);
  for (const Preset& preset : presets_) presetBox_->addItem(QString::fromStdString(preset.spec.name));
  connect(presetBox_, QOverload<int>::of(&QComboBox::activated), this, &SpecPanel::choosePreset);
  auto* loadButton = new QPushButton(tr("Load…"));
  auto* saveButton = new QPushButton(tr("Save…"));
  connect(loadButton, &QPushButton::clicked, this, &SpecPanel::loadWithDialog);
  connect(saveButton, &QPushButton::clicked, this, &SpecPanel::saveWithDialog);
  presetRow->addWidget(presetBox_, 1);
  presetRow->addWidget(loadButton);
  presetRow->addWidget(saveButton);
  form->addRow(tr("Preset"), presetRow);
  return header;
}

QWidget* SpecPanel::makeGroup(SpecGroup group, std::vector<QLabel*>& labels) {
  auto* box = new QGroupBox(tr(specGroupTitle(group)));
  auto* form = new QFormLayout(box);
  // Each label level with its editor, also when a problem shows under the editor.
  form->setLabelAlignment((form->labelAlignment() & Qt::AlignHorizontal_Mask) | Qt::AlignTop);
  for (const SpecField& field : specFields()) {
    if (field.group != group) continue;
    if (field.kind == SpecFieldKind::Check) {  // its label is its own text, across the row
      form->addRow(makeCheck(field));
      continue;
    }
    auto* label = new QLabel(tr(field.label));
    labels.push_back(label);
    QWidget* editor = field.kind == SpecFieldKind::Choice ? makeChoice(field) : makeFieldEditor(field);
    label->setToolTip(editor->toolTip());
    if (field.kind != SpecFieldKind::Choice) label->setFixedHeight(editors_.back().edit->sizeHint().height());
    form->addRow(label, editor);
  }
  return box;
}

QWidget* SpecPanel::makeChoice(const SpecField& field) {
  auto* choice = new QComboBox;
  choice->setObjectName(qs(field.key));
  choice->addItem(autoText(), static_cast<int>(OptionSetting::Auto));
  choice->addItem(offText(), static_cast<int>(OptionSetting::Off));
  const QString tip = fieldTip(field);
  choice->setToolTip(tip);
  connect(choice, QOverload<int>::of(&QComboBox::activated), this, [this] { applyEdits(); });
  toggles_.push_back({&field, choice, nullptr});
  // As wide as the line edits, the unit's column left empty.
  auto* row = new QWidget;
  row->setToolTip(tip);
  auto* line = new QHBoxLayout(row);
  line->setContentsMargins(0, 0, 0, 0);
  line->addWidget(choice, 1);
  auto* noUnit = new QLabel;
  noUnit->setMinimumWidth(unitColumnWidth(noUnit->fontMetrics()));
  line->addWidget(noUnit);
  return row;
}

QCheckBox* SpecPanel::makeCheck(const SpecField& field) {
  auto* check = new QCheckBox(tr(field.label));
  check->setObjectName(qs(field.key));
  check->setToolTip(fieldTip(field));
  connect(check, &QCheckBox::toggled, this, [this](bool on) {
    followFixedCentre(on);
    applyEdits();
  });
  toggles_.push_back({&field, nullptr, check});
  return check;
}

SpecPanel::Editor* SpecPanel::editorOf(std::string_view key) {
  for (Editor& e : editors_)
    if (e.field->key == key) return &e;
  return nullptr;
}

void SpecPanel::followFixedCentre(bool fixedCentre) {
  Editor* carry = editorOf("hand_motion.carry_m");
  if (!carry) return;
  const std::optional<double> shown = parseNumber(carry->edit->text(), locale());
  if (fixedCentre)
    carry->edit->setText(numberText(0.0, locale()));
  else if (shown && *shown == 0.0)
    carry->edit->setText(numberText(kHandCarry, locale()));
  carry->edit->setEnabled(!fixedCentre);
}

QWidget* SpecPanel::makeFieldEditor(const SpecField& field) {
  auto* edit = new QLineEdit;
  const QString key = qs(field.key);
  edit->setObjectName(field.component < 0 ? key : key % QLatin1Char('[') %
                                                      QString::number(field.component) %
                                                      QLatin1Char(']'));
  edit->setAlignment(Qt::AlignRight);
  if (field.blankIsZero && field.zeroMeans) edit->setPlaceholderText(tr(field.zeroMeans));
  const QString tip = fieldTip(field);
  edit->setToolTip(tip);
  connect(edit, &QLineEdit::editingFinished, this, [this] { applyEdits(); });

  auto* problem = new QLabel;
  problem->setObjectName(edit->objectName() % QStringLiteral(":problem"));
  problem->setProperty(kReasonProperty, true);
  problem->setWordWrap(true);
  QFont small = problem->font();
  if (small.pointSizeF() > 0.0) small.setPointSizeF(small.pointSizeF() * kReasonFontScale);
  problem->setFont(small);
  problem->hide();
  editors_.push_back({&field, edit, problem, QString()});

  auto* unit = new QLabel(unitText(field.unit));
  unit->setMinimumWidth(unitColumnWidth(unit->fontMetrics()));

  auto* row = new QWidget;
  row->setToolTip(tip);
  auto* line = new QHBoxLayout(row);
  line->setContentsMargins(0, 0, 0, 0);
  line->addWidget(edit, 1);
  line->addWidget(unit);
  return row;
}

void SpecPanel::setSpec(const SensorSpec& spec) {
  spec_ = spec;
  for (Editor& e : editors_) {
    e.shownText = editorText(*e.field, spec_);
    e.edit->setText(e.shownText);
  }
  for (const Toggle& t : toggles_) {
    const QSignalBlocker blockChoice(t.choice), blockCheck(t.check);
    if (t.choice) t.choice->setCurrentIndex(t.choice->findData(static_cast<int>(t.field->settingOf(spec_))));
    if (t.check) t.check->setChecked(t.field->flagOf(spec_));
  }
  if (Editor* carry = editorOf("hand_motion.carry_m")) carry->edit->setEnabled(!spec_.handMotion.fixedCentre);
  nameEdit_->setText(QString::fromStdString(spec_.name));
  showProblems(problemsOf(validateSpec(spec_), {}));
  showPreset();
}

void SpecPanel::showPreset() {
  const QByteArray json = io::sensorSpecToJson(spec_);
  int match = -1;
  for (std::size_t i = 0; i < presets_.size() && match < 0; ++i)
    if (io::sensorSpecToJson(presets_[i].spec) == json) match = static_cast<int>(i);
  const int custom = static_cast<int>(presets_.size());
  if (match >= 0) {
    presetBox_->setCurrentIndex(match);
    if (presetBox_->count() > custom) presetBox_->removeItem(custom);
    return;
  }
  if (presetBox_->count() == custom) presetBox_->addItem(tr("custom"));
  presetBox_->setCurrentIndex(custom);
}

QString SpecPanel::presetText() const { return presetBox_->currentText(); }

void SpecPanel::showUseProblems(const QStringList& problems) {
  std::vector<Problem> all = problems_;
  for (const QString& problem : problems) {
    const auto colon = problem.indexOf(QStringLiteral(": "));  // int in Qt 5, qsizetype in Qt 6
    const std::string key = colon > 0 ? problem.left(colon).toStdString() : std::string();
    const QString reason = colon > 0 ? problem.mid(colon + 2) : problem;
    std::vector<Editor*> editors;
    for (Editor& e : editors_)
      if (!key.empty() && e.field->key == key) editors.push_back(&e);
    if (editors.empty()) {
      all.push_back({messageFor(nullptr, key.empty() ? std::string_view() : key, reason), reason, {}});
      continue;
    }
    for (Editor* e : editors) all.push_back({messageFor(e->field, e->field->key, reason), reason, {e}});
  }
  showProblems(all);
}

bool SpecPanel::applyEdits() {
  SensorSpec candidate = spec_;
  candidate.name = nameEdit_->text().toStdString();
  bool changed = candidate.name != spec_.name;
  std::vector<Problem> problems;
  std::vector<Editor*> edited;
  for (const Toggle& t : toggles_) {
    if (t.check && t.check->isChecked() != t.field->flagOf(candidate)) {
      *t.field->flag(candidate) = t.check->isChecked();
      changed = true;
    }
    if (t.choice) {
      const auto setting = static_cast<OptionSetting>(t.choice->currentData().toInt());
      changed = changed || setting != t.field->settingOf(candidate);
      *t.field->setting(candidate) = setting;
    }
  }
  for (Editor& e : editors_) {
    if (e.edit->text().trimmed() == e.shownText) continue;
    edited.push_back(&e);
    const QString reason = readEditor(e, candidate, changed);
    if (!reason.isEmpty()) problems.push_back({messageFor(e.field, e.field->key, reason), reason, {&e}});
  }
  const std::vector<SpecProblem> found = validateSpec(candidate);
  for (Problem& p : problemsOf(found, edited)) problems.push_back(std::move(p));
  for (Editor* e : edited) {
    const bool reported = std::any_of(problems.begin(), problems.end(), [&](const Problem& p) {
      return std::find(p.editors.begin(), p.editors.end(), e) != p.editors.end();
    });
    const QString reason = reported ? QString() : limitReason(*e->field, candidate);
    if (!reason.isEmpty()) problems.push_back({messageFor(e->field, e->field->key, reason), reason, {e}});
  }
  showProblems(problems);
  if (!problems.empty()) return false;

  spec_ = candidate;
  for (Editor* e : edited) {
    // An option shows its word as the panel writes it ("Auto" typed shows "auto").
    if (e->field->kind == SpecFieldKind::Option) e->edit->setText(editorText(*e->field, spec_));
    e->shownText = e->edit->text().trimmed();
  }
  showPreset();
  if (changed) emit specChanged(spec_);
  return true;
}

QString SpecPanel::editorText(const SpecField& field, const SensorSpec& spec) const {
  const double value = field.displayValue(spec);
  if (field.kind == SpecFieldKind::Option && field.settingOf(spec) == OptionSetting::Auto) return autoText();
  if (field.kind == SpecFieldKind::Option && value == 0.0) return offText();
  return field.blankIsZero && value == 0.0 ? QString() : numberText(value, locale());
}

QString SpecPanel::readEditor(const Editor& editor, SensorSpec& candidate, bool& changed) const {
  const SpecField& field = *editor.field;
  const QString text = editor.edit->text().trimmed();
  if (field.kind == SpecFieldKind::Option && (isAutoText(text) || isOffText(text))) {
    // A word: the setting, with no value in force until a log decides it.
    const OptionSetting setting = isAutoText(text) ? OptionSetting::Auto : OptionSetting::Off;
    changed = changed || setting != field.settingOf(candidate) || field.displayValue(candidate) != 0.0;
    *field.setting(candidate) = setting;
    field.setDisplayValue(candidate, 0.0);
    return {};
  }
  const std::optional<double> value =
      field.blankIsZero && text.isEmpty() ? std::optional<double>(0.0) : parseNumber(text, locale());
  if (!value)
    return field.kind == SpecFieldKind::Option ? tr("“%1” is not “%2”, “%3” or a number").arg(text, autoText(), offText())
                                               : tr("“%1” is not a number").arg(text);
  if (field.kind == SpecFieldKind::Whole && std::floor(*value) != *value) return tr("must be a whole number");
  if (std::abs(*value) > field.plausibleMaximum)
    return tr("%1 %2 is more than is plausible (%3 %2); is it in the right unit?")
        .arg(text, unitText(field.unit), numberText(field.plausibleMaximum, locale()));
  changed = changed || *value != field.displayValue(candidate);
  if (field.kind == SpecFieldKind::Option) {
    // As the spec file reads it: 0 is off, any other number a value (validateSpec
    // refuses a negative one).
    const OptionSetting setting = *value == 0.0 ? OptionSetting::Off : OptionSetting::Value;
    changed = changed || setting != field.settingOf(candidate);
    *field.setting(candidate) = setting;
  }
  field.setDisplayValue(candidate, *value);
  return {};
}

QString SpecPanel::limitReason(const SpecField& field, const SensorSpec& candidate) const {
  const std::optional<io::SpecLimit> limit = io::specLimit(field.key);
  if (!limit) return {};
  const double value = field.displayValue(candidate);
  if ((limit->zeroAllowed && value == 0.0) || (value >= limit->low && value <= limit->high)) return {};
  const QString low = numberText(limit->low, locale()), high = numberText(limit->high, locale());
  if (!limit->zeroAllowed) return tr("must lie between %1 and %2").arg(low, high);
  return field.blankIsZero ? tr("must lie between %1 and %2, or be empty").arg(low, high)
                           : tr("must lie between %1 and %2, or be 0").arg(low, high);
}

std::vector<SpecPanel::Problem> SpecPanel::problemsOf(const std::vector<SpecProblem>& found,
                                                      const std::vector<Editor*>& edited) {
  std::vector<Problem> problems;
  std::vector<std::string> seen;  // validateSpec names a three-number key per bad number
  for (const SpecProblem& problem : found) {
    if (std::find(seen.begin(), seen.end(), problem.key) != seen.end()) continue;
    seen.push_back(problem.key);
    // The editors of the key: those just edited if any (the one component of three
    // the user changed), else all of them.
    std::vector<Editor*> editors;
    for (Editor* e : edited)
      if (e->field->key == problem.key) editors.push_back(e);
    if (editors.empty())
      for (Editor& e : editors_)
        if (e.field->key == problem.key) editors.push_back(&e);
    const QString reason = QCoreApplication::translate("imucal::SpecProblem", problem.reason.c_str());
    if (editors.empty()) {
      problems.push_back({messageFor(nullptr, problem.key, reason), reason, {}});
      continue;
    }
    for (Editor* e : editors)
      problems.push_back({messageFor(e->field, problem.key, reason), reason, {e}});
  }
  return problems;
}

QString SpecPanel::fieldName(const SpecField& field) const {
  return tr("%1 › %2").arg(tr(specGroupTitle(field.group)), tr(field.label));
}

QString SpecPanel::messageFor(const SpecField* field, std::string_view key,
                              const QString& reason) const {
  if (!field) return tr("%1: %2").arg(qs(key), reason);
  return tr("%1 (%2): %3").arg(fieldName(*field), qs(key), reason);
}

QStringList SpecPanel::problems() const {
  QStringList messages;
  for (const Problem& p : problems_) messages << p.message;
  return messages;
}

void SpecPanel::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  const int room = fieldsArea_->width() - fieldsArea_->verticalScrollBar()->sizeHint().width();
  columns_->setDirection(room >= twoColumnWidth_ ? QBoxLayout::LeftToRight : QBoxLayout::TopToBottom);
  QTimer::singleShot(0, this, &SpecPanel::placeProblemLabels);  // once the layouts have moved the editors
}

void SpecPanel::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  QTimer::singleShot(0, this, &SpecPanel::placeProblemLabels);
}

void SpecPanel::placeProblemLabels() {
  QWidget* fields = fieldsArea_->widget();
  fields->layout()->activate();
  for (Editor& e : editors_) {
    if (e.problem->isHidden()) continue;
    // Under the editor and its unit, as wide as the two.
    const QWidget* row = e.edit->parentWidget();
    const QPoint at = row->mapTo(fields, QPoint(e.edit->x(), row->height()));
    const int width = std::max(e.edit->width(), row->width() - e.edit->x());
    e.problem->setFixedWidth(width);
    e.problem->setFixedHeight(e.problem->heightForWidth(width));
    e.problem->move(at);
    e.problem->raise();
  }
}

QSize SpecPanel::sizeHint() const {
  // The scroll area's own hint is capped; the fields say what they need.
  const QSize area = fieldsArea_->sizeHint();
  const QSize fields =
      fieldsArea_->widget()->sizeHint() + QSize(fieldsArea_->verticalScrollBar()->sizeHint().width(), 0);
  const QMargins margins = layout()->contentsMargins();
  const QSize hint = QWidget::sizeHint();
  return {std::max(hint.width(), fields.width() + margins.left() + margins.right()),
          hint.height() - area.height() + fields.height()};
}

void SpecPanel::showProblems(const std::vector<Problem>& problems) {
  problems_ = problems;
  for (Editor& e : editors_) {
    QStringList reasons;
    for (const Problem& p : problems_)
      if (std::find(p.editors.begin(), p.editors.end(), &e) != p.editors.end()) reasons << p.reason;
    markProblem(e.edit, !reasons.isEmpty());
    e.problem->setText(reasons.join(QLatin1Char('\n')));
    e.problem->setVisible(!reasons.isEmpty());
  }
  placeProblemLabels();
  showSummary();
}

void SpecPanel::showSummary() {
  QStringList fields;
  for (const Editor& e : editors_)
    if (!e.problem->text().isEmpty()) fields << fieldName(*e.field);
  QStringList lines;
  if (fields.size() == 1)
    lines << tr("1 field needs attention: %1").arg(fields.front());
  else if (fields.size() > 1)
    lines << tr("%1 fields need attention: %2").arg(fields.size()).arg(fields.join(tr(", ")));
  for (const Problem& p : problems_)
    if (p.editors.empty()) lines << p.message;  // nothing to show it beside
  summaryLabel_->setStyleSheet(lines.isEmpty() ? QString() : QStringLiteral("color: #b00000;"));
  summaryLabel_->setText(lines.isEmpty() ? tr("The spec is valid.") : lines.join(QLatin1Char('\n')));
}

bool SpecPanel::loadFile(const QString& path) {
  try {
    setSpec(io::readSensorSpec(path.toStdString()));
  } catch (const io::InputError& error) {
    showProblems({{tr("Not loaded: %1").arg(QString::fromStdString(error.what())), {}, {}}});
    return false;
  }
  emit specChanged(spec_);
  return true;
}

bool SpecPanel::saveFile(const QString& path) {
  if (!applyEdits()) {
    std::vector<Problem> problems = problems_;
    problems.push_back({tr("Not saved: correct the marked fields first."), {}, {}});
    showProblems(problems);
    return false;
  }
  try {
    io::writeSensorSpec(path.toStdString(), spec_);
  } catch (const io::InputError& error) {
    showProblems({{tr("Not saved: %1").arg(QString::fromStdString(error.what())), {}, {}}});
    return false;
  }
  return true;
}

void SpecPanel::choosePreset(int index) {
  if (index < 0 || index >= static_cast<int>(presets_.size())) {
    showPreset();  // "custom" is no spec to choose
    return;
  }
  setSpec(presets_[static_cast<std::size_t>(index)].spec);
  emit specChanged(spec_);
}

void SpecPanel::loadWithDialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Load sensor spec"), QString(),
                                                    tr("Sensor specs (*.json)"));
  if (!path.isEmpty()) loadFile(path);
}

void SpecPanel::saveWithDialog() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save sensor spec"), QString(),
                                                    tr("Sensor specs (*.json)"));
  if (!path.isEmpty()) saveFile(path);
}

}  // namespace imucal::widgets
