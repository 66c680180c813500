#include "editor/StabilityPanel.h"

#include "flight/FlightSummaryView.h"
#include "editor/LiveFlight.h"
#include "widgets/UnitSystem.h"

#include <QBrush>
#include <QColor>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHeaderView>
#include <QScrollBar>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QSettings>
#include <QSlider>

#include <algorithm>
#include <cmath>

namespace loft::ui {

namespace {
constexpr int kMachSteps = 100;  // slider units per Mach
}

StabilityPanel::StabilityPanel(LiveAnalysis* analysis, QWidget* parent)
    : QWidget(parent), analysis_(analysis)
{
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    auto* form = new QFormLayout;
    outer->addLayout(form);
    auto mk = [this] {
        auto* l = new QLabel(this);
        l->setTextInteractionFlags(Qt::TextSelectableByMouse);
        return l;
    };
    mass_ = mk();
    cg_ = mk();
    cp_ = mk();
    cna_ = mk();
    margin_ = mk();
    marginPercent_ = mk();
    motor_ = mk();
    QFont big = margin_->font();
    big.setBold(true);
    big.setPointSizeF(big.pointSizeF() * 1.25);
    margin_->setFont(big);
    margin_->setWordWrap(true);
    motor_->setWordWrap(true);

    machSlider_ = new QSlider(Qt::Horizontal, this);
    machSlider_->setRange(0, 2 * kMachSteps);
    machSlider_->setValue(static_cast<int>(analysis->mach() * kMachSteps + 0.5));
    machLabel_ = new QLabel(this);
    machLabel_->setMinimumWidth(machLabel_->fontMetrics().horizontalAdvance("0.000"));
    auto* machRow = new QHBoxLayout;
    machRow->addWidget(machSlider_, 1);
    machRow->addWidget(machLabel_);

    upper_ = new QDoubleSpinBox(this);
    upper_->setRange(1.0, 20.0);
    upper_->setSingleStep(0.5);
    upper_->setSuffix(tr(" cal"));
    upper_->setValue(QSettings().value("stability/upperWarning", 3.0).toDouble());

    // The two choices above the numbers: which simulation's motor, which named configuration.
    auto choice = [this, form](const char* name, const QString& label, const QString& tip, QLabel** labelOut) {
        auto* box = new QComboBox(this);
        box->setObjectName(QString::fromLatin1(name));
        box->setToolTip(tip);
        box->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        box->setMinimumContentsLength(12);
        *labelOut = new QLabel(label, this);
        form->addRow(*labelOut, box);
        return box;
    };
    configuration_ = choice("configuration", tr("Simulation"),
                            tr("The simulation whose motor the numbers are for (its motor in the aft-most stage "
                               "that flies); the design and its active simulation do not change"),
                            &configurationLabel_);
    named_ = choice("namedConfiguration", tr("Configuration"),
                    tr("The motor configuration the numbers are for: which stages fly and each mount's motor "
                       "(Motor \u2192 Motor configurations); the design does not change"),
                    &namedLabel_);
    form->addRow(tr("Motor"), motor_);
    form->addRow(tr("Mass"), mass_);
    form->addRow(tr("CG"), cg_);
    form->addRow(tr("CP"), cp_);
    form->addRow(tr("CN\u03b1"), cna_);
    form->addRow(tr("Stability margin"), margin_);
    form->addRow(tr("Margin / length"), marginPercent_);
    form->addRow(tr("Mach"), machRow);
    form->addRow(tr("Warn above"), upper_);
    const std::pair<const char*, QString> flightRows[] = {
        {"apogee", tr("Apogee")},
        {"max_velocity", tr("Max. velocity")},
        {"rail_exit_velocity", tr("Rail exit velocity")},
        {"optimum_delay", tr("Optimum delay")},
    };
    for (const auto& [key, label] : flightRows) {
        QLabel* v = mk();
        v->setText(QStringLiteral("\u2014"));
        v->setToolTip(tr("Predicted by flying the design after every edit"));
        form->addRow(label, v);
        flight_.append({QString::fromLatin1(key), v});
    }
    // The live flight flies the active simulation: said when the numbers above are for another.
    flightNote_ = new QLabel(tr("Apogee and speeds: the active simulation's flight (Simulations tab)"), this);
    flightNote_->setObjectName(QStringLiteral("flightNote"));
    flightNote_->setWordWrap(true);
    flightNote_->setStyleSheet(QStringLiteral("color: gray"));
    flightNote_->hide();
    form->addRow(flightNote_);

    // A staged rocket: the full stack and each stack above a separation.
    stacks_ = new QTableWidget(0, 5, this);
    stacks_->setObjectName(QStringLiteral("stacks"));
    stacks_->setHorizontalHeaderLabels({tr("Stack"), tr("Mass"), tr("CG"), tr("CP"), tr("Margin")});
    stacks_->setToolTip(tr("The full stack on the pad, then the stack above each separation, each with its "
                           "own motors loaded"));
    stacks_->verticalHeader()->hide();
    stacks_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    stacks_->setSelectionMode(QAbstractItemView::NoSelection);
    stacks_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    for (int c = 1; c < 5; ++c)
        stacks_->horizontalHeader()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
    stacks_->hide();
    outer->addWidget(stacks_);

    parts_ = new QTableWidget(0, 3, this);
    parts_->setHorizontalHeaderLabels({tr("Part"), tr("CN\u03b1 (/rad)"), tr("CP")});
    parts_->verticalHeader()->hide();
    parts_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    parts_->setSelectionMode(QAbstractItemView::NoSelection);
    parts_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    parts_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    parts_->horizontalHeader()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
    parts_->setMinimumHeight(60);
    outer->addWidget(parts_, 1);

    connect(machSlider_, &QSlider::valueChanged, this, [this](int v) {
        analysis_->setMach(static_cast<double>(v) / kMachSteps);
    });
    connect(upper_, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, [this](double v) {
        QSettings().setValue("stability/upperWarning", v);
        refresh();
    });
    connect(configuration_, QOverload<int>::of(&QComboBox::activated), this, [this](int item) {
        analysis_->setConfiguration(configuration_->itemData(item).toInt());
        refreshConfigurations();  // the configuration follows the chosen simulation's
    });
    connect(named_, QOverload<int>::of(&QComboBox::activated), this, [this](int item) {
        analysis_->setNamedConfiguration(named_->itemData(item).toString().toStdString());
        refreshConfigurations();
    });
    connect(analysis->document(), &DesignDocument::changed, this, [this](unsigned flags) {
        if (flags & (ChangeSimulations | ChangeMotor | ChangeDocument | ChangeConfigurations))
            refreshConfigurations();
    });
    refreshConfigurations();
    connect(analysis, &LiveAnalysis::updated, this, &StabilityPanel::refresh);
    connect(&UnitSystem::instance(), &UnitSystem::changed, this, &StabilityPanel::refresh);
    refresh();
}

double StabilityPanel::upperThreshold() const
{
    return upper_->value();
}

void StabilityPanel::setUpperThreshold(double cal)
{
    upper_->setValue(cal);
}

void StabilityPanel::setLiveFlight(LiveFlight* live)
{
    live_ = live;
    connect(live, &LiveFlight::updated, this, &StabilityPanel::refreshFlight);
    connect(&UnitSystem::instance(), &UnitSystem::changed, this, &StabilityPanel::refreshFlight);
    refreshFlight();
}

QString StabilityPanel::flightText(const QString& key) const
{
    for (const auto& f : flight_)
        if (f.first == key)
            return f.second->text();
    return {};
}

void StabilityPanel::refreshFlight()
{
    const bool ok = live_ && live_->hasOutcome() && live_->last().ran && live_->last().result.ok();
    for (const auto& f : flight_) {
        if (!ok) {
            f.second->setText(QStringLiteral("\u2014"));
            continue;
        }
        const FlightResult& r = live_->last().result;
        const double v = f.first == "apogee"               ? r.apogee_m
                         : f.first == "max_velocity"       ? r.maxVelocity_mps
                         : f.first == "rail_exit_velocity" ? r.railExitVelocity_mps
                                                           : r.optimumDelay_s();
        // The optimum delay is a time: formatted as the summary's times.
        f.second->setText(FlightSummaryView::formatValue(f.first == "optimum_delay" ? "time_to_apogee" : f.first, v));
    }
}

void StabilityPanel::refreshConfigurations()
{
    const Design& d = analysis_->document()->design();
    const int n = static_cast<int>(d.simulations.size());
    int shown = analysis_->configuration();
    if (shown >= n)
        shown = -1;  // its simulation was deleted: follow the active one
    if (shown != analysis_->configuration())
        analysis_->setConfiguration(shown);
    const int current = shown < 0 ? d.activeSimulation : shown;
    configuration_->clear();
    for (int i = 0; i < n; ++i) {
        const SimulationCase& c = d.simulations[static_cast<size_t>(i)];
        // The active entry's motor is the design's own (the list entry may lag behind it).
        const std::string& ref = i == d.activeSimulation ? d.motorRef : c.motorRef;
        QString text = QString::fromStdString(c.name);
        if (!ref.empty())
            text += QStringLiteral(" — ") + QString::fromStdString(ref);
        if (i == d.activeSimulation)
            text += tr(" (active)");
        configuration_->addItem(text, i == d.activeSimulation ? -1 : i);
    }
    configuration_->setCurrentIndex(current);
    const bool several = n > 1;
    configuration_->setVisible(several);
    configurationLabel_->setVisible(several);

    // "as built" and every named configuration; the simulation's own is marked.
    const std::string& simulations = shown < 0 || shown == d.activeSimulation
                                         ? d.configuration
                                         : d.simulations[static_cast<size_t>(shown)].configuration;
    const std::string now = analysis_->shownConfiguration();
    named_->clear();
    named_->addItem(tr("as built"), QString());
    for (const MotorConfiguration& c : d.configurations)
        named_->addItem(QString::fromStdString(c.name), QString::fromStdString(c.name));
    for (int i = 0; i < named_->count(); ++i)
        if (named_->itemData(i).toString().toStdString() == simulations)
            named_->setItemText(i, named_->itemText(i) + tr(" (simulation's)"));
    named_->setCurrentIndex(std::max(0, named_->findData(QString::fromStdString(now))));
    const bool named = !d.configurations.empty();
    named_->setVisible(named);
    namedLabel_->setVisible(named);
    flightNote_->setVisible((shown >= 0 && shown != d.activeSimulation) || now != d.configuration);
}

QString StabilityPanel::stackText(int row, int column) const
{
    const QTableWidgetItem* item = stacks_->item(row, column);
    return item ? item->text() : QString();
}

void StabilityPanel::refreshStacks()
{
    const DesignAnalysis& a = analysis_->current();
    const UnitSystem& u = UnitSystem::instance();
    const bool staged = a.stacks.size() > 1;
    stacks_->setVisible(staged);
    stacks_->setRowCount(staged ? static_cast<int>(a.stacks.size()) : 0);
    if (!staged)
        return;
    for (size_t i = 0; i < a.stacks.size(); ++i) {
        const StackStability& st = a.stacks[i];
        const int r = static_cast<int>(i);
        const QString dash = QStringLiteral("\u2014");
        const bool ok = st.error.empty() && std::isfinite(st.report.margin_cal);
        const QString texts[] = {
            QString::fromStdString(st.name) + (st.hasMotor ? QString() : tr(" (no motor)")),
            ok ? u.format(st.report.mass_kg, Quantity::Mass) : dash,
            ok ? u.format(st.report.cg_m, Quantity::Length) : dash,
            ok ? u.format(st.report.cp_m, Quantity::Length) : dash,
            ok ? tr("%1\u00a0cal").arg(st.report.margin_cal, 0, 'f', 2) : dash,
        };
        for (int c = 0; c < 5; ++c) {
            QTableWidgetItem* item = stacks_->item(r, c);
            if (!item) {
                item = new QTableWidgetItem;
                if (c > 0)
                    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
                stacks_->setItem(r, c, item);
            }
            item->setText(texts[c]);
            item->setToolTip(st.error.empty() ? QString() : QString::fromStdString(st.error));
            // The margin in the colours of the main margin (low red, high orange, else green).
            if (c == 4)
                item->setForeground(!ok ? QBrush()
                                    : st.report.margin_cal < 1.0 ? QBrush(QColor(0xc6, 0x28, 0x28))
                                    : st.report.margin_cal > upper_->value() ? QBrush(QColor(0xe6, 0x51, 0x00))
                                                                             : QBrush(QColor(0x2e, 0x7d, 0x32)));
        }
    }
    // Every row in sight (a few stages at most), above the horizontal scroll bar a narrow panel
    // needs; a stack's full name is its first cell's tooltip.
    for (int r = 0; r < stacks_->rowCount(); ++r)
        if (QTableWidgetItem* item = stacks_->item(r, 0); item && item->toolTip().isEmpty())
            item->setToolTip(item->text());
    stacks_->setFixedHeight(stacks_->horizontalHeader()->sizeHint().height() + 2 * stacks_->frameWidth()
                            + stacks_->rowHeight(0) * stacks_->rowCount()
                            + stacks_->horizontalScrollBar()->sizeHint().height());
}

QString StabilityPanel::massText() const
{
    return mass_->text();
}

QString StabilityPanel::marginText() const
{
    return margin_->text();
}

void StabilityPanel::refresh()
{
    const DesignAnalysis& a = analysis_->current();
    const UnitSystem& u = UnitSystem::instance();
    machLabel_->setText(QString::number(a.mach, 'f', 2));
    motor_->setText(a.hasMotor ? tr("%1 (loaded)").arg(a.motorName) : tr("none"));
    if (!a.valid) {
        for (QLabel* l : {mass_, cg_, cp_, cna_, marginPercent_})
            l->setText(QStringLiteral("\u2014"));
        margin_->setText(a.error.isEmpty() ? QStringLiteral("\u2014") : a.error);
        margin_->setStyleSheet({});
        parts_->setRowCount(0);
        refreshStacks();
        state_ = QStringLiteral("invalid");
        return;
    }
    refreshStacks();
    const StabilityReport& s = a.stability;
    mass_->setText(u.format(s.mass_kg, Quantity::Mass));
    cg_->setText(u.format(s.cg_m, Quantity::Length));
    cp_->setText(u.format(s.cp_m, Quantity::Length));
    cna_->setText(QString::number(s.cnAlpha, 'f', 3) + tr(" /rad"));
    margin_->setText(tr("%1\u00a0cal").arg(s.margin_cal, 0, 'f', 2));
    // Rows are reused: recreating items on every edit doubled the panel's update time.
    parts_->setRowCount(static_cast<int>(s.components.size()));
    auto cell = [this](int r, int c, const QString& text, bool right) {
        QTableWidgetItem* item = parts_->item(r, c);
        if (!item) {
            item = new QTableWidgetItem;
            if (right)
                item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            parts_->setItem(r, c, item);
        }
        if (item->text() != text)
            item->setText(text);
    };
    for (size_t i = 0; i < s.components.size(); ++i) {
        const ComponentAero& c = s.components[i];
        const int r = static_cast<int>(i);
        cell(r, 0, QString::fromStdString(c.name), false);
        cell(r, 1, QString::number(c.cnAlpha, 'f', 3), true);
        cell(r, 2, c.cnAlpha != 0.0 ? u.format(c.cp_m, Quantity::Length) : QStringLiteral("\u2014"), true);
    }
    marginPercent_->setText(QString::number(s.margin_percent, 'f', 1) + " %");
    if (s.margin_cal < 1.0) {
        state_ = QStringLiteral("low");
        margin_->setStyleSheet(QStringLiteral("color: #c62828;"));
        margin_->setToolTip(tr("Below 1 caliber: the rocket may not fly straight."));
    } else if (s.margin_cal > upper_->value()) {
        state_ = QStringLiteral("high");
        margin_->setStyleSheet(QStringLiteral("color: #e65100;"));
        margin_->setToolTip(tr("Very stable: expect weathercocking into the wind."));
    } else {
        state_ = QStringLiteral("ok");
        margin_->setStyleSheet(QStringLiteral("color: #2e7d32;"));
        margin_->setToolTip({});
    }
}

} // namespace loft::ui
