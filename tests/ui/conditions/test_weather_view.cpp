// The day's weather on the Launch conditions page: the weather file is picked in its path field
// (SetTablePathCommand, one undo step), the launch time typed in UTC (SetLaunchTimeCommand, one
// undo step, written to the .loft text), the chart shows temperature and wind speed against
// altitude, and a warning names the problem when the site is outside the file's grid or the time
// outside its times. Reference for the chart's points: the weather file's own profile
// (WeatherFile::profileAt, tested against ncdump in tests/core/weather).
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

// Bella Lui's site (bella_lui.loft: 47.213476 N, 9.003336 E, 407 m).
void atBellaLui(DesignDocument& doc)
{
    const auto set = [&](int index, double v) {
        doc.undoStack()->push(new SetPropertyCommand(&doc, PropertyTarget::conditions(), index, false, v));
    };
    set(LaunchConditions::Latitude, degToRad(47.213476));
    set(LaunchConditions::Longitude, degToRad(9.003336));
    set(LaunchConditions::SiteElevation, 407);
}

void typeTime(WeatherProfileView* v, const QString& text)
{
    v->timeEdit()->setFocus();
    v->timeEdit()->setText(text);
    emit v->timeEdit()->editingFinished();
    v->timeEdit()->clearFocus();
}

} // namespace

class TestWeatherView : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { uitest::isolateSettings(); }

    void pickFileAndTimeShowsTheProfile()
    {
        DesignDocument doc;
        doc.open(uitest::examplePath("estes-alpha-c6.loft"));
        atBellaLui(doc);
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
        doc.open(uitest::examplePath("estes-alpha-c6.loft"));
        atBellaLui(doc);
        doc.undoStack()->push(new SetPropertyCommand(&doc, PropertyTarget::conditions(), LaunchConditions::Latitude,
                                                     false, degToRad(latitude)));
        ConditionsPanel page(&doc);
        doc.undoStack()->push(new SetTablePathCommand(&doc, DesignDocument::WeatherFile, kBella));
        typeTime(page.weather(), time);
        QVERIFY2(page.weather()->warningText().contains(expect), qPrintable(page.weather()->warningText()));
        QVERIFY(page.weather()->chartView()->isHidden());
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
