#include "AboutText.h"

#include <QObject>

#include "core/Version.h"
#include "core/map/NaturalEarth.h"

namespace sharksim::app {

QString aboutHtml() {
  return QObject::tr(
             "<h3>SharkSim %1</h3>"
             "<p>Shows animal tracking data in 3D and flags data-quality problems: duplicate "
             "and reversed time stamps, gaps, implausible speeds and spikes.</p>"
             "<p>Licence: GPL-3.0-or-later.</p>"
             "<p><b>Method</b>: C. Blizard (2013), <i>Shark Sim: A Procedural Method of "
             "Animating Leopard Sharks Based on Raw Location Data</i> (thesis).</p>"
             "<p><b>Bundled data</b></p><ul>"
             "<li>Bearded seals (<i>Erignathus barbatus</i>), Argos fixes: CC0, R package "
             "<i>crawl</i>; NOAA Alaska Fisheries Science Center, Marine Mammal Laboratory.</li>"
             "<li>Atlantic storm tracks: R package <i>dplyr</i> (MIT); NOAA HURDAT2, public "
             "domain.</li>"
             "<li>Thesis example points (Table A.1): Blizard 2013.</li>"
             "<li>Leopard shark AUV track: synthetic, made for this project.</li></ul>"
             "<p><b>Map</b>: %3. Lines of latitude and longitude, and the user's own layers, "
             "are drawn in the track's own projection.</p>"
             "<p>Built with Qt %2, VTK, GDAL and GeographicLib.</p>")
      .arg(QString::fromLatin1(SHARKSIM_VERSION), QString::fromLatin1(qVersion()),
           QString::fromUtf8(naturalEarthAttribution()).toHtmlEscaped());
}

}  // namespace sharksim::app
