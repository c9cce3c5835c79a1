// What Help > About says: version, licence and where the bundled data come from.
#pragma once

#include <QString>

namespace sharksim::app {

QString aboutHtml();

}  // namespace sharksim::app
