// Help > About names the version the build was made as (LOFT_VERSION, from the top-level
// project()), the licence of the LICENSE file, and every source the issue asks to credit.
#include "AboutDialog.h"

#include <QApplication>
#include <QtTest>

class TestAboutDialog : public QObject {
    Q_OBJECT
private slots:
    void namesVersionLicenceAndCredits()
    {
        QCoreApplication::setApplicationVersion(LOFT_VERSION);
        const QString text = loft::ui::aboutText();
        QVERIFY(text.contains(QStringLiteral("Loft " LOFT_VERSION)));
        QVERIFY(text.contains("GPL-3.0-or-later"));
        for (const char* credit : {"BIRD", "OpenRocket technical documentation", "ThrustCurve.org", "RocketPy"})
            QVERIFY2(text.contains(credit), credit);
    }

    void licenceFileIsTheGpl3()
    {
        QFile f(LOFT_SOURCE_DIR "/LICENSE");
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray head = f.read(200);
        QVERIFY(head.contains("GNU GENERAL PUBLIC LICENSE"));
        QVERIFY(head.contains("Version 3"));
    }
};

QTEST_MAIN(TestAboutDialog)
#include "test_about_dialog.moc"
