#include "report/discrete_input.h"

#include <QJsonArray>

#include "imucal/io/terms_json.h"

namespace imucal::report {

DiscreteInput readDiscreteInput(const std::string& path) {
  const io::TermsFile file = io::readTermsFile(path);
  DiscreteInput discrete;
  discrete.terms = {file.value, file.sigma};
  for (const QJsonValue& note : file.extra.value(QStringLiteral("notes")).toArray())
    discrete.notes.push_back(note.toString().toStdString());
  return discrete;
}

}  // namespace imucal::report
