// loft-cli given the files the fuzzing found (issue 15, section 1): each is refused with exit
// status 2 and a message that names the file, instead of flying, spinning or calling a motor file
// "not well-formed XML".
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <fstream>

namespace {

struct Run {
    int exitCode = -1;
    QString err;
};

Run cli(const QStringList& args)
{
    QProcess p;
    p.start(LOFT_CLI_PATH, args);
    p.waitForFinished(120000);
    return {p.exitCode(), QString::fromUtf8(p.readAllStandardError())};
}

QString write(const QTemporaryDir& dir, const char* name, const std::string& text)
{
    const QString path = dir.filePath(name);
    std::ofstream(path.toStdString(), std::ios::binary) << text;
    return path;
}

const QString kExample = QString(LOFT_RESOURCES_DIR) + "/examples/l2-dual-deploy.loft";
const char* kHugeThrust = "H1 29 100 P 0.1 0.2 XX\n0.1 100\n0.5 1e308\n1.0 0\n";

} // namespace

class TestCliBadFiles : public QObject {
    Q_OBJECT
private slots:
    void motorWithHugeThrustIsRefused()
    {
        QTemporaryDir dir;
        const QString path = write(dir, "huge.eng", kHugeThrust);
        const Run r = cli({"motor", path});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(path + ":3: thrust:"), qPrintable(r.err));
    }

    void simulateWithHugeThrustMotorIsRefused()
    {
        QTemporaryDir dir;
        const QString path = write(dir, "huge.eng", kHugeThrust);
        const Run r = cli({"simulate", kExample, "--motor", path});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(path + ":3: thrust:"), qPrintable(r.err));
    }

    void emptyDesignNamesItsFile()
    {
        QTemporaryDir dir;
        const QString path = write(dir, "empty.loft", "<loft version=\"1\"/>\n");
        for (const char* command : {"simulate", "stability"}) {
            const Run r = cli({command, path});
            QCOMPARE(r.exitCode, 2);
            QVERIFY2(r.err.contains(path + ": rocket:"), qPrintable(r.err));
        }
    }

    void motorFileGivenToSimulate()
    {
        const QString motor = QString(LOFT_SHARED_DIR) + "/motors/parser-cases/test1.eng";
        const Run r = cli({"simulate", motor});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(motor) && r.err.contains("RASP motor file") && r.err.contains("loft-cli motor")
                     && !r.err.contains("XML"),
                 qPrintable(r.err));
    }
};

QTEST_GUILESS_MAIN(TestCliBadFiles)
#include "test_cli_bad_files.moc"
