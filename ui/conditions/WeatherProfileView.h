#pragma once
// The day's weather on the Launch conditions page: the launch time (UTC) the weather file is read
// at, a chart of temperature and wind speed against altitude above sea level (the profile the
// flight flies: the file's levels over the site at that time, core/weather), and a warning when
// the site is outside the file's grid or the time outside its times (the reader's message, which
// names the file and the field). Editing the time pushes one SetLaunchTimeCommand; the view
// follows the document (undo, redo, open). With a weather file, the Monte Carlo launch window
// (two UTC instants: each run's launch instant is drawn uniformly between them and flies its own
// instant's weather; both empty: none) is edited below the time as one SetLaunchWindowCommand; a
// window with one end only, or an end before its start, is refused where it is typed, with a
// message. Hidden parts: without a weather file only the time field shows; the file is picked in
// the data-table paths (TablePathsEditor).
#include "DesignDocument.h"

#include <QWidget>

class QChartView;
class QFormLayout;
class QLabel;
class QLineEdit;

namespace loft::ui {

class WeatherProfileView : public QWidget {
    Q_OBJECT
public:
    explicit WeatherProfileView(DesignDocument* doc, QWidget* parent = nullptr);

    QLineEdit* timeEdit() const { return time_; }
    QLineEdit* windowStartEdit() const { return windowStart_; }
    QLineEdit* windowEndEdit() const { return windowEnd_; }
    // Whether the launch window's row shows (only with a weather file).
    bool windowShown() const;
    QChartView* chartView() const { return view_; }
    // The warning shown (empty when none).
    QString warningText() const;

private:
    void refresh();
    void pushTime();
    void pushWindow();

    DesignDocument* doc_;
    QFormLayout* form_;
    QLineEdit* time_;
    QLineEdit* windowStart_;
    QLineEdit* windowEnd_;
    QWidget* windowRow_;
    QLabel* warning_;
    QChartView* view_;
    std::string shownKey_;  // what the chart was drawn from (path, site, time)
};

} // namespace loft::ui
