#include "AboutDialog.h"

#include <QCoreApplication>
#include <QMessageBox>

namespace loft::ui {

QString aboutText()
{
    return QCoreApplication::translate(
               "AboutDialog",
               "<h3>Loft %1</h3>"
               "<p>Design high-power model rockets and predict their flight.</p>"
               "<p>Licence: GNU General Public License, version 3 or (at your option) any later "
               "version (GPL-3.0-or-later). Loft comes with no warranty.</p>"
               "<p><b>Credits</b></p>"
               "<ul>"
               "<li>The BIRD thesis (Brigham Young University–Idaho, 2014), the project's "
               "starting point: its ideas, with its errors corrected.</li>"
               "<li>Sampo Niskanen, <i>OpenRocket technical documentation</i> and his 2009 "
               "thesis: the aerodynamic and flight methods.</li>"
               "<li>Thrust curves of the bundled motor library: ThrustCurve.org's data as "
               "cached by the OpenRocket and RocketPy projects (RASP and RockSim files).</li>"
               "<li>RocketPy's published flight data (motors, drag tables, weather and measured "
               "flights of university teams), used to validate Loft against real flights.</li>"
               "</ul>"
               "<p>Built with Qt %2, Eigen, pugixml, libzip and zlib.</p>")
        .arg(QCoreApplication::applicationVersion(), QString::fromLatin1(qVersion()));
}

void showAboutDialog(QWidget* parent)
{
    QMessageBox::about(parent, QCoreApplication::translate("AboutDialog", "About Loft"), aboutText());
}

} // namespace loft::ui
