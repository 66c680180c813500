#pragma once
// Help > About: the program's version, licence and the sources its methods and data come from.
// aboutText() is the dialog's whole content (rich text), kept apart so tests can read it.
#include <QString>

class QWidget;

namespace loft::ui {

// Version (QApplication::applicationVersion(), set from LOFT_VERSION), licence
// (GPL-3.0-or-later, the LICENSE file) and credits: the BIRD thesis, OpenRocket's technical
// documentation, the thrust-curve data's origin and RocketPy's published flight data.
QString aboutText();

void showAboutDialog(QWidget* parent);

} // namespace loft::ui
