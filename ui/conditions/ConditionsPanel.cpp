#include "conditions/ConditionsPanel.h"

#include "widgets/PageLayout.h"
#include "editor/PropertyEditor.h"
#include "conditions/TablePathsEditor.h"
#include "conditions/WeatherProfileView.h"
#include "conditions/WindLevelsTable.h"

#include <QGroupBox>
#include <QHBoxLayout>
#include <QVBoxLayout>

namespace loft::ui {

namespace {
QGroupBox* group(const QString& title, QWidget* content, QWidget* parent)
{
    auto* g = new QGroupBox(title, parent);
    auto* l = new QVBoxLayout(g);
    l->addWidget(content);
    return g;
}
} // namespace

ConditionsPanel::ConditionsPanel(DesignDocument* doc, QWidget* parent) : QWidget(parent)
{
    conditions_ = new PropertyEditor(doc, this);
    conditions_->setTarget(PropertyTarget::conditions());
    options_ = new PropertyEditor(doc, this);
    options_->setTarget(PropertyTarget::options());
    wind_ = new WindLevelsTable(doc, this);

    auto* left = new QWidget(this);
    auto* ll = new QVBoxLayout(left);
    ll->addWidget(group(tr("Launch site, rail and wind"), conditions_, left));
    tables_ = new TablePathsEditor(doc, {DesignDocument::AtmosphereTable, DesignDocument::DragTablePowerOff,
                                         DesignDocument::DragTablePowerOn}, this);
    ll->addWidget(group(tr("Data tables"), tables_, left));
    // The day's weather: the file, the launch time and the profile it gives.
    auto* weather = new QWidget(left);
    auto* wl = new QVBoxLayout(weather);
    wl->setContentsMargins(0, 0, 0, 0);
    weatherFile_ = new TablePathsEditor(doc, {DesignDocument::WeatherFile}, weather);
    weatherView_ = new WeatherProfileView(doc, weather);
    wl->addWidget(weatherFile_);
    wl->addWidget(weatherView_);
    ll->addStretch(1);
    auto* right = new QWidget(this);
    auto* rl = new QVBoxLayout(right);
    weather->setParent(right);
    rl->addWidget(group(tr("Weather of the day"), weather, right), 2);
    rl->addWidget(group(tr("Wind levels"), wind_, right), 1);
    rl->addWidget(group(tr("Simulation options"), options_, right));

    auto* inner = new QWidget(this);
    auto* h = new QHBoxLayout(inner);
    h->addWidget(left, 1);
    h->addWidget(right, 1);
    auto* l = new QVBoxLayout(this);
    l->setContentsMargins(0, 0, 0, 0);
    l->addWidget(scrollArea(inner, this));
}

} // namespace loft::ui
