// The day's weather on the Launch conditions page: the weather file is picked in its path field
// (SetTablePathCommand, one undo step), the launch time typed in UTC (SetLaunchTimeCommand, one
// undo step, written to the .loft text), the chart shows temperature and wind speed against
// altitude, and a warning names the problem when the site is outside the file's grid or the time
// outside its times. Reference for the chart's points: the weather file's own profile
// (WeatherFile::profileAt, tested against ncdump in tests/core/weather). The Monte Carlo launch
// window (issue 13 section 1) is typed below the time: one undo step, written to the .loft text,
// refused with a message when one end is missing or the end is before the start, and a window
// outside the file's times is the reader's warning.
#include "DesignDocument.h"
#include "UiTestSupport.h"
#include "commands/SetPropertyCommand.h"
#include "commands/SetTablePathCommand.h"
#include "conditions/ConditionsPanel.h"
#include "conditions/TablePathsEditor.h"
#include "conditions/WeatherProfileView.h"
#include "util/Angles.h"
#include "util/UtcTime.h"
#include "weather/WeatherFile.h"

#include <QChart>
#include <QChartView>
#include <QLineEdit>
#include <QLineSeries>
#include <QtTest>

#include <cmath>

using namespace loft;
using namespace loft::ui;

namespace {

const QString kBella = QString(LOFT_SHARED_DIR) + "/validation-inputs/weather/bella_lui_weather_data_ERA5.nc";

// The example rocket at Bella Lui's site (bella_lui.loft: 47.213476 N, 9.003336 E, 407 m).
void openAtBellaLui(DesignDocument& doc)
{
    doc.open(uitest::examplePath("estes-alpha-c6.loft"));
    const auto set = [&](int index, double v) {
        doc.undoStack()->push(new SetPropertyCommand(&doc, PropertyTarget::conditions(), index, false, v));
    };
    set(LaunchConditions::Latitude, degToRad(47.213476));
    set(LaunchConditions::Longitude, degToRad(9.003336));
    set(LaunchConditions::SiteElevation, 407);
}

// Types `text` into a field and leaves it, as a user does.
void typeInto(QLineEdit* e, const QString& text)
{
    e->setFocus();
    e->setText(text);
    emit e->editingFinished();
    e->clearFocus();
}

void typeTime(WeatherProfileView* v, const QString& text)
{
    typeInto(v->timeEdit(), text);
}

} // namespace

class TestWeatherView : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { uitest::isolateSettings(); }

    void pickFileAndTimeShowsTheProfile()
    {
        DesignDocument doc;
        openAtBellaLui(doc);
        ConditionsPanel page(&doc);
        WeatherProfileView* v = page.weather();
        QVERIFY(v->chartView()->isHidden());

        const int before = doc.undoStack()->count();
        doc.undoStack()->push(new SetTablePathCommand(&doc, DesignDocument::WeatherFile, kBella));
        QCOMPARE(page.weatherFile()->edit(DesignDocument::WeatherFile)->text(), kBella);
        QVERIFY(page.weatherFile()->statusText(DesignDocument::WeatherFile).contains("2020-02-22T00:00:00Z"));
        // A model grid needs the time: the reader's message, naming the file.
        QVERIFY2(v->warningText().contains("launch time"), qPrintable(v->warningText()));

        typeTime(v, "2020-02-22T13:00:00Z");
        QCOMPARE(doc.undoStack()->count(), before + 2);
        QCOMPARE(doc.launchTime(), parseUtcTime("2020-02-22T13:00:00Z"));
        QVERIFY(uitest::designText(doc.design()).contains("<launch_time_utc>2020-02-22T13:00:00Z</launch_time_utc>"));
        QVERIFY2(v->warningText().isEmpty(), qPrintable(v->warningText()));
        QVERIFY(!v->chartView()->isHidden());

        const QList<QAbstractSeries*> series = v->chartView()->chart()->series();
        QCOMPARE(series.size(), 2);
        const auto* temperature = qobject_cast<QLineSeries*>(series[0]);
        const auto* wind = qobject_cast<QLineSeries*>(series[1]);
        QVERIFY(temperature && wind);
        const SoundingData want = WeatherFile::open(kBella.toStdString())
                                      .profileAt(47.213476, 9.003336, parseUtcTime("2020-02-22T13:00:00Z"));
        QVERIFY(temperature->count() >= 5);
        for (int i = 0; i < temperature->count(); ++i) {
            const size_t k = static_cast<size_t>(i);
            QVERIFY(std::fabs(temperature->at(i).x() - want.temperature_K[k]) < 1e-9);
            QVERIFY(std::fabs(temperature->at(i).y() - want.altitude_m[k]) < 1e-9);
            QVERIFY(std::fabs(wind->at(i).x() - want.windSpeed_mps[k]) < 1e-9);
        }

        doc.undoStack()->undo();
        QVERIFY(std::isnan(doc.launchTime()));
        QVERIFY(v->timeEdit()->text().isEmpty());
    }

    void warnsOutsideTheGridAndTheTimes_data()
    {
        QTest::addColumn<double>("latitude");
        QTest::addColumn<QString>("time");
        QTest::addColumn<QString>("expect");
        QTest::newRow("site outside the grid") << 40.0 << "2020-02-22T13:00:00Z" << "outside the file's grid";
        QTest::newRow("time outside the file") << 47.213476 << "2020-02-23T13:00:00Z" << "outside the file's times";
    }
    void warnsOutsideTheGridAndTheTimes()
    {
        QFETCH(double, latitude);
        QFETCH(QString, time);
        QFETCH(QString, expect);
        DesignDocument doc;
        openAtBellaLui(doc);
        doc.undoStack()->push(new SetPropertyCommand(&doc, PropertyTarget::conditions(), LaunchConditions::Latitude,
                                                     false, degToRad(latitude)));
        ConditionsPanel page(&doc);
        doc.undoStack()->push(new SetTablePathCommand(&doc, DesignDocument::WeatherFile, kBella));
        typeTime(page.weather(), time);
        QVERIFY2(page.weather()->warningText().contains(expect), qPrintable(page.weather()->warningText()));
        QVERIFY(page.weather()->chartView()->isHidden());
    }

    void launchWindowIsEdited()
    {
        DesignDocument doc;
        openAtBellaLui(doc);
        ConditionsPanel page(&doc);
        WeatherProfileView* v = page.weather();
        QVERIFY(!v->windowShown());  // without a weather file Monte Carlo has no window to draw from
        doc.undoStack()->push(new SetTablePathCommand(&doc, DesignDocument::WeatherFile, kBella));
        typeTime(v, "2020-02-22T13:00:00Z");
        QVERIFY(v->windowShown());
        const int before = doc.undoStack()->count();

        // One end only: a message, nothing changes yet.
        typeInto(v->windowStartEdit(), "2020-02-22T10:00:00Z");
        QCOMPARE(doc.undoStack()->count(), before);
        QVERIFY2(v->warningText().contains("needs both"), qPrintable(v->warningText()));
        typeInto(v->windowEndEdit(), "2020-02-22T16:00:00Z");
        QCOMPARE(doc.undoStack()->count(), before + 1);
        QVERIFY2(v->warningText().isEmpty(), qPrintable(v->warningText()));
        const LaunchConditions& c = doc.design().conditions;
        QCOMPARE(c.launchWindowStart_s, parseUtcTime("2020-02-22T10:00:00Z"));
        QCOMPARE(c.launchWindowEnd_s, parseUtcTime("2020-02-22T16:00:00Z"));
        QVERIFY(uitest::designText(doc.design())
                    .contains(R"(<launch_time_window start="2020-02-22T10:00:00Z" end="2020-02-22T16:00:00Z")"));

        // An end before the start is refused where it is typed.
        typeInto(v->windowEndEdit(), "2020-02-22T09:00:00Z");
        QCOMPARE(doc.undoStack()->count(), before + 1);
        QVERIFY2(v->warningText().contains("before its start"), qPrintable(v->warningText()));
        QCOMPARE(c.launchWindowEnd_s, parseUtcTime("2020-02-22T16:00:00Z"));

        // A window beyond the file's times: the reader's message (Monte Carlo would refuse it).
        typeInto(v->windowEndEdit(), "2020-02-24T16:00:00Z");
        QCOMPARE(doc.undoStack()->count(), before + 2);
        QVERIFY2(v->warningText().contains("launch window"), qPrintable(v->warningText()));

        // Undo takes the window back; both fields emptied clears it.
        doc.undoStack()->undo();
        QCOMPARE(v->windowEndEdit()->text(), QString("2020-02-22T16:00:00Z"));
        typeInto(v->windowStartEdit(), "");
        typeInto(v->windowEndEdit(), "");
        QVERIFY(!c.hasLaunchWindow());
        QVERIFY(std::isnan(c.launchWindowStart_s) && std::isnan(c.launchWindowEnd_s));
        QVERIFY(!uitest::designText(doc.design()).contains("launch_time_window"));
    }

    // A time that is not ISO 8601 UTC is refused where it is typed: no undo step, a message.
    void badTimeIsRefused()
    {
        DesignDocument doc;
        doc.open(uitest::examplePath("estes-alpha-c6.loft"));
        ConditionsPanel page(&doc);
        const int before = doc.undoStack()->count();
        typeTime(page.weather(), "tomorrow noon");
        QCOMPARE(doc.undoStack()->count(), before);
        QVERIFY(page.weather()->warningText().contains("tomorrow noon"));
    }
};

QTEST_MAIN(TestWeatherView)
#include "test_weather_view.moc"
