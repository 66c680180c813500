// writeFileAtomically, the one way Loft replaces a user's file: the new text or, on failure, the
// old file untouched and no temporary file left behind; permissions kept; links followed.
#include "FileText.h"
#include "util/AtomicFile.h"
#include "util/InputError.h"

#include <QDir>
#include <QTemporaryDir>
#include <QtTest>

#include <fstream>
#include <thread>
#include <vector>
#include <sys/stat.h>
#include <unistd.h>

using namespace loft;
using loft::test::readText;

class TestAtomicFile : public QObject {
    Q_OBJECT
private slots:
    void replacesAndKeepsPermissions()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const std::string path = dir.filePath("report.xml").toStdString();
        writeFileAtomically(path, "first\n");
        QCOMPARE(readText(path), std::string("first\n"));
        QCOMPARE(::chmod(path.c_str(), 0604), 0);
        writeFileAtomically(path, std::string("second\0line\n", 12));  // bytes, not a C string
        QCOMPARE(readText(path), std::string("second\0line\n", 12));
        struct stat st {};
        QCOMPARE(::stat(path.c_str(), &st), 0);
        QCOMPARE(static_cast<int>(st.st_mode & 0777), 0604);
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList{"report.xml"});
    }

    // The piece-by-piece writer: the file is the pieces in order, an empty piece adds nothing,
    // and a writer that stops at once leaves an empty file.
    void writesPieces()
    {
        QTemporaryDir dir;
        const std::string path = dir.filePath("samples.csv").toStdString();
        const std::vector<std::string> pieces{"# head\n", "", "0,1\n", std::string(100000, 'x')};
        size_t next = 0;
        writeFileAtomically(path, [&](std::string& piece) {
            if (next == pieces.size())
                return false;
            piece += pieces[next++];
            return true;
        });
        QCOMPARE(readText(path), "# head\n0,1\n" + std::string(100000, 'x'));
        writeFileAtomically(path, [](std::string&) { return false; });
        QCOMPARE(readText(path), std::string());
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList{"samples.csv"});
    }

    void followsSymbolicLinks()
    {
        QTemporaryDir dir;
        const std::string target = dir.filePath("flight.csv").toStdString();
        const std::string link = dir.filePath("latest.csv").toStdString();
        writeFileAtomically(target, "old");
        QCOMPARE(::symlink(target.c_str(), link.c_str()), 0);
        writeFileAtomically(link, "new");
        struct stat ls {};
        QCOMPARE(::lstat(link.c_str(), &ls), 0);
        QVERIFY(S_ISLNK(ls.st_mode));
        QCOMPARE(readText(target), std::string("new"));
    }

    void pipesAndDevicesAreWrittenTo()
    {
        // A FIFO stays a FIFO and its reader gets the bytes; /dev/null stays a device.
        QTemporaryDir dir;
        const std::string fifo = dir.filePath("pipe").toStdString();
        QCOMPARE(::mkfifo(fifo.c_str(), 0600), 0);
        std::string received;
        std::thread reader([&] { received = readText(fifo); });
        writeFileAtomically(fifo, "through the pipe\n");
        reader.join();
        QCOMPARE(received, std::string("through the pipe\n"));
        struct stat st {};
        QCOMPARE(::stat(fifo.c_str(), &st), 0);
        QVERIFY(S_ISFIFO(st.st_mode));
        writeFileAtomically("/dev/null", "discarded");
        QCOMPARE(::stat("/dev/null", &st), 0);
        QVERIFY(S_ISCHR(st.st_mode));
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden | QDir::System), QStringList{"pipe"});
    }

    void failureKeepsWhatWasThere()
    {
        QTemporaryDir dir;
        // A directory in the way: the rename fails; its contents and the folder stay as they were.
        const std::string target = dir.filePath("samples.csv").toStdString();
        QVERIFY(QDir(dir.path()).mkdir("samples.csv"));
        std::ofstream(target + "/keep.txt") << "precious";
        try {
            writeFileAtomically(target, "x");
            QFAIL("expected InputError");
        } catch (const InputError& e) {
            QCOMPARE(e.where().file, target);
            QVERIFY(std::string(e.what()).find("cannot replace the file") != std::string::npos);
        }
        QCOMPARE(readText(target + "/keep.txt"), std::string("precious"));
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList{});

        // A missing folder: named in the error, nothing created.
        const std::string nowhere = dir.filePath("no-folder/out.xml").toStdString();
        try {
            writeFileAtomically(nowhere, "x");
            QFAIL("expected InputError");
        } catch (const InputError& e) {
            QCOMPARE(e.where().file, nowhere);
        }
    }
};

QTEST_APPLESS_MAIN(TestAtomicFile)
#include "test_atomic_file.moc"
