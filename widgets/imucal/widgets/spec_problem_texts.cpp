#include "imucal/widgets/spec_problem_texts.h"

#include <QtGlobal>

namespace imucal::widgets {

const std::vector<const char*>& specProblemTexts() {
  static const std::vector<const char*> texts = {
      QT_TRANSLATE_NOOP("imucal::SpecProblem", "must be greater than 0"),
      QT_TRANSLATE_NOOP("imucal::SpecProblem", "must not be negative"),
      QT_TRANSLATE_NOOP("imucal::SpecProblem", "must lie between -89.99 and 89.99 (at a pole north is not defined)"),
      QT_TRANSLATE_NOOP("imucal::SpecProblem", "must lie between -100000 and 100000"),
      QT_TRANSLATE_NOOP("imucal::SpecProblem", "must be a number"),
      QT_TRANSLATE_NOOP("imucal::SpecProblem", "must be at least 1"),
      QT_TRANSLATE_NOOP("imucal::SpecProblem", "must be at least 2 (the still detector needs 1.8 s to decide)"),
      QT_TRANSLATE_NOOP("imucal::SpecProblem", "must lie between 0 and 0.9"),
      QT_TRANSLATE_NOOP("imucal::SpecProblem", "must be finite and shorter than 1 m"),
  };
  return texts;
}

}  // namespace imucal::widgets
