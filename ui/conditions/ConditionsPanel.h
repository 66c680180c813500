#pragma once
// Launch conditions and simulation options, saved with the design: two generic property forms
// (LaunchConditions, SimulationOptions), the wind-levels table and the data-table paths
// (atmosphere sounding, drag tables), and the day's weather (file, launch time, profile chart).
#include "DesignDocument.h"

#include <QWidget>

namespace loft::ui {

class PropertyEditor;
class TablePathsEditor;
class WeatherProfileView;
class WindLevelsTable;

class ConditionsPanel : public QWidget {
    Q_OBJECT
public:
    explicit ConditionsPanel(DesignDocument* doc, QWidget* parent = nullptr);
    PropertyEditor* conditionsEditor() const { return conditions_; }
    PropertyEditor* optionsEditor() const { return options_; }
    WindLevelsTable* windLevels() const { return wind_; }
    TablePathsEditor* tablePaths() const { return tables_; }
    TablePathsEditor* weatherFile() const { return weatherFile_; }
    WeatherProfileView* weather() const { return weatherView_; }

private:
    PropertyEditor* conditions_;
    PropertyEditor* options_;
    WindLevelsTable* wind_;
    TablePathsEditor* tables_;
    TablePathsEditor* weatherFile_;
    WeatherProfileView* weatherView_;
};

} // namespace loft::ui
