#include "flight/SimulationsPage.h"

#include "flight/SimulationRunner.h"
#include "widgets/UnitSystem.h"
#include "commands/SetConfigurationsCommand.h"
#include "commands/SetSimulationsCommand.h"
#include "io/LoftFile.h"
#include "model/MotorConfigurations.h"
#include "model/Simulations.h"
#include "motors/MotorConfigurationsDialog.h"
#include "motor/Motor.h"
#include "sim/FlightSummaryFields.h"

#include <QComboBox>
#include <QCryptographicHash>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent>

#include <algorithm>
#include <cmath>

namespace loft::ui {

namespace {

QString motorName(const SimulationCase& c)
{
    if (c.motor)
        return QString::fromStdString(c.motor->manufacturer + " " + c.motor->designation);
    return c.motorRef.empty() ? QObject::tr("none") : QString::fromStdString(c.motorRef);
}

// "123.4 m" for Loft's value, with OpenRocket's beside it when the file stored one.
QString valueText(bool ran, double loft, double openRocket, Quantity q, LengthScale scale)
{
    const UnitSystem& u = UnitSystem::instance();
    QString t = ran ? u.format(loft, q, scale) : QStringLiteral("\u2014");
    if (!std::isnan(openRocket))
        t += QObject::tr(" (OpenRocket %1)").arg(u.format(openRocket, q, scale));
    return t;
}

} // namespace

std::string SimulationsPage::fingerprint(const Design& d, int index)
{
    // The simulation alone, unnamed, without stored results or Monte Carlo settings: what the
    // nominal flight depends on.
    Design one = simulationDesign(d, index);
    SimulationCase only = captureSimulation(one, "");
    one.simulations.assign(1, only);
    one.activeSimulation = 0;
    one.dispersion = DispersionSettings{};
    std::string text = serializeLoft(one);
    // A curve given by the file rather than by reference (an .ork configuration) counts too.
    if (one.motor)
        text += "\n" + one.motor->id() + " " + std::to_string(one.motor->totalImpulse_ns());
    return text;
}

std::string SimulationsPage::inputsDigest(const Design& d, int index)
{
    const QByteArray text = QByteArray::fromStdString(fingerprint(d, index));
    return QCryptographicHash::hash(text, QCryptographicHash::Sha256).toHex().toStdString();
}

SimulationsPage::SimulationsPage(DesignDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc)
{
    table_ = new QTableWidget(0, ColumnCount, this);
    table_->setHorizontalHeaderLabels({tr("Simulation"), tr("Motor"), tr("Configuration"), tr("Status"), tr("Apogee"),
                                       tr("Max velocity"), tr("Time to apogee"), tr("Optimum delay"),
                                       tr("Ground hit velocity")});
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->verticalHeader()->hide();

    run_ = new QPushButton(tr("Run"), this);
    runAll_ = new QPushButton(tr("Run all"), this);
    add_ = new QPushButton(tr("New (copy)"), this);
    remove_ = new QPushButton(tr("Delete"), this);
    rename_ = new QPushButton(tr("Rename\u2026"), this);
    activate_ = new QPushButton(tr("Make active"), this);
    activate_->setToolTip(tr("The active simulation is the one the Launch conditions and Flight pages edit and fly"));
    configurations_ = new QPushButton(tr("Motor configurations\u2026"), this);
    configurations_->setToolTip(tr("The design's named motor configurations: which stages fly and which motor "
                                   "each mount holds"));
    note_ = new QLabel(tr("The active simulation (\u25cf) is the one the Launch conditions and Flight pages edit. "
                          "Double-click a row to make it active."),
                       this);
    note_->setWordWrap(true);

    auto* buttons = new QHBoxLayout;
    for (QPushButton* b : {run_, runAll_, add_, remove_, rename_, activate_})
        buttons->addWidget(b);
    buttons->addStretch(1);
    buttons->addWidget(configurations_);
    auto* l = new QVBoxLayout(this);
    l->addLayout(buttons);
    l->addWidget(note_);
    l->addWidget(table_, 1);

    connect(run_, &QPushButton::clicked, this, &SimulationsPage::runSelected);
    connect(runAll_, &QPushButton::clicked, this, &SimulationsPage::runAll);
    connect(add_, &QPushButton::clicked, this, &SimulationsPage::addCopyOfSelected);
    connect(remove_, &QPushButton::clicked, this, &SimulationsPage::removeSelected);
    connect(rename_, &QPushButton::clicked, this, &SimulationsPage::askRenameSelected);
    connect(activate_, &QPushButton::clicked, this, [this] { activateRow(selectedRow()); });
    connect(configurations_, &QPushButton::clicked, this, [this] { MotorConfigurationsDialog::showFor(doc_, this); });
    connect(table_, &QTableWidget::cellDoubleClicked, this, [this](int row, int) { activateRow(row); });
    connect(table_, &QTableWidget::itemSelectionChanged, this, [this] {
        const int row = selectedRow();
        remove_->setEnabled(row >= 0 && doc_->design().simulations.size() > 1);
        rename_->setEnabled(row >= 0);
        activate_->setEnabled(row >= 0 && row != doc_->design().activeSimulation);
    });
    connect(doc_, &DesignDocument::changed, this, &SimulationsPage::refresh);
    connect(&UnitSystem::instance(), &UnitSystem::changed, this, &SimulationsPage::refresh);
    connect(&watcher_, &QFutureWatcherBase::finished, this, &SimulationsPage::onFinished);
    refresh();
}

SimulationsPage::~SimulationsPage()
{
    waitForFinished();
}

void SimulationsPage::refreshConfigurationChoice(int row, const std::string& flown)
{
    const Design& d = doc_->design();
    auto* box = new QComboBox;
    box->addItem(tr("as built"), QString());
    for (const MotorConfiguration& c : d.configurations)
        box->addItem(QString::fromStdString(c.name), QString::fromStdString(c.name));
    const int at = box->findData(QString::fromStdString(flown));
    box->setCurrentIndex(std::max(at, 0));
    box->setEnabled(!d.configurations.empty());
    box->setToolTip(d.configurations.empty()
                        ? tr("The design has no named motor configurations (Motor configurations\u2026)")
                        : tr("The motor configuration this simulation flies"));
    connect(box, QOverload<int>::of(&QComboBox::activated), this,
            [this, row, box](int i) { setRowConfiguration(row, box->itemData(i).toString()); });
    table_->setCellWidget(row, ConfigurationCol, box);
}

QComboBox* SimulationsPage::configurationChoice(int row) const
{
    return qobject_cast<QComboBox*>(table_->cellWidget(row, ConfigurationCol));
}

bool SimulationsPage::setRowConfiguration(int row, const QString& configuration)
{
    const Design& d = doc_->design();
    const std::string name = configuration.toStdString();
    if (row < 0 || row >= static_cast<int>(d.simulations.size()) || (!name.empty() && !findConfiguration(d, name)))
        return false;
    const std::string& now = row == d.activeSimulation ? d.configuration : d.simulations[static_cast<size_t>(row)].configuration;
    if (now == name)
        return false;
    const QString sim = QString::fromStdString(d.simulations[static_cast<size_t>(row)].name);
    return editConfigurations(doc_,
                              name.empty() ? tr("%1 flies the design as built").arg(sim)
                                           : tr("%1 flies configuration %2").arg(sim, configuration),
                              [&](Design& copy) {
                                  if (row == copy.activeSimulation)
                                      copy.configuration = name;
                                  else
                                      copy.simulations[static_cast<size_t>(row)].configuration = name;
                                  return true;
                              });
}

int SimulationsPage::selectedRow() const
{
    const auto rows = table_->selectionModel()->selectedRows();
    return rows.isEmpty() ? -1 : rows.front().row();
}

QString SimulationsPage::statusText(int row) const
{
    const Design& d = doc_->design();
    if (row < 0 || row >= static_cast<int>(d.simulations.size()))
        return {};
    const SavedFlightResults& r = d.simulations[static_cast<size_t>(row)].loft;
    using S = SavedFlightResults::Status;
    if (r.status == S::NotRun)
        return tr("not run");
    if (r.inputs != inputsDigest(d, row))
        return tr("outdated");
    if (r.status == S::CouldNotRun)
        return tr("could not run");
    return r.status == S::Flown ? tr("up to date") : tr("failed");
}

void SimulationsPage::refresh()
{
    const Design& d = doc_->design();
    const int selected = selectedRow();
    const int n = static_cast<int>(d.simulations.size());
    table_->setRowCount(n);
    for (int r = 0; r < n; ++r) {
        const SimulationCase& c = d.simulations[static_cast<size_t>(r)];
        // The active entry's own settings fields are not its home (Design.h): show the design's.
        const SimulationCase shown = r == d.activeSimulation ? captureSimulation(d, c.name) : c;
        const SavedFlightResults& rec = c.loft;
        const bool ok = rec.status == SavedFlightResults::Status::Flown;
        const StoredFlightResults& o = c.openRocket;
        const QString name = (r == d.activeSimulation ? QStringLiteral("\u25cf ") : QStringLiteral("   "))
                             + QString::fromStdString(c.name);
        const QString status = statusText(r);
        const QStringList cells{
            name,
            motorName(shown),
            QString(),  // the configuration choice below
            status,
            valueText(ok, rec.value("apogee_m"), o.apogee_m, Quantity::Length, LengthScale::Distance),
            valueText(ok, rec.value("max_velocity_mps"), o.maxVelocity_mps, Quantity::Speed, LengthScale::Part),
            valueText(ok, rec.value("time_to_apogee_s"), o.timeToApogee_s, Quantity::Time, LengthScale::Part),
            valueText(ok, rec.value("optimum_delay_s"), o.optimumDelay_s, Quantity::Time, LengthScale::Part),
            valueText(ok, rec.value("ground_hit_velocity_mps"), o.groundHitVelocity_mps, Quantity::Speed,
                      LengthScale::Part),
        };
        for (int col = 0; col < ColumnCount; ++col) {
            auto* item = table_->item(r, col);
            if (!item)
                table_->setItem(r, col, item = new QTableWidgetItem);
            item->setText(cells[col]);
            QFont f = item->font();
            f.setBold(r == d.activeSimulation);
            item->setFont(f);
        }
        refreshConfigurationChoice(r, shown.configuration);
        table_->item(r, StatusCol)->setToolTip(QString::fromStdString(rec.message));
        table_->item(r, StatusCol)->setForeground(status == tr("up to date") ? QColor(0x2e, 0x7d, 0x32)
                                                  : status == tr("not run")  ? palette().color(QPalette::Text)
                                                                             : QColor(0xe6, 0x51, 0x00));
    }
    if (selected >= 0 && selected < n)
        table_->selectRow(selected);
    const bool busy = isRunning();
    run_->setEnabled(!busy && n > 0);
    runAll_->setEnabled(!busy && n > 0);
    remove_->setEnabled(selectedRow() >= 0 && n > 1);
    rename_->setEnabled(selectedRow() >= 0);
    activate_->setEnabled(selectedRow() >= 0 && selectedRow() != d.activeSimulation);
}

bool SimulationsPage::isRunning() const
{
    return watcher_.isRunning();
}

void SimulationsPage::waitForFinished()
{
    if (watcher_.isRunning()) {
        watcher_.waitForFinished();
        onFinished();
    }
}

bool SimulationsPage::run(const std::vector<int>& rows)
{
    if (isRunning())
        return false;
    const Design& d = doc_->design();
    std::vector<Job> jobs;
    for (int r : rows)
        if (r >= 0 && r < static_cast<int>(d.simulations.size()))
            jobs.push_back({d.simulations[static_cast<size_t>(r)].name, inputsDigest(d, r), simulationDesign(d, r)});
    if (jobs.empty())
        return false;
    watcher_.setFuture(QtConcurrent::run([jobs = std::move(jobs)] {
        std::vector<std::pair<std::string, SavedFlightResults>> out;
        for (const Job& j : jobs) {
            const SimulationOutcome o = runSimulation(j.design, nullptr, nullptr, false);
            using S = SavedFlightResults::Status;
            SavedFlightResults r;
            r.status = !o.ran ? S::CouldNotRun : o.result.ok() ? S::Flown : S::Failed;
            r.message = o.ran ? o.result.failureMessage : o.error.toStdString();
            r.inputs = j.inputs;
            // Every summary value the flight has (the motor's delays are not at hand here, so
            // no recommended delay).
            if (o.ran)
                for (const FlightSummaryField& f : flightSummaryFields())
                    if (const std::optional<double> v = f.value(o.result, {}); v && std::isfinite(*v))
                        r.values.emplace_back(f.key, *v);
            out.emplace_back(j.name, std::move(r));
        }
        return out;
    }));
    refresh();
    return true;
}

void SimulationsPage::onFinished()
{
    if (!watcher_.future().isValid() || watcher_.future().resultCount() == 0)
        return;
    const auto results = watcher_.result();
    watcher_.setFuture({});
    for (const auto& [name, rec] : results)
        doc_->setSimulationResults(name, rec);
    refresh();
    emit runFinished();
}

bool SimulationsPage::runSelected()
{
    const int row = selectedRow();
    return run({row >= 0 ? row : doc_->design().activeSimulation});
}

bool SimulationsPage::runAll()
{
    std::vector<int> rows;
    for (int r = 0; r < static_cast<int>(doc_->design().simulations.size()); ++r)
        rows.push_back(r);
    return run(rows);
}

void SimulationsPage::addCopyOfSelected()
{
    std::vector<SimulationCase> list = SetSimulationsCommand::currentList(doc_);
    const int row = selectedRow() >= 0 ? selectedRow() : doc_->design().activeSimulation;
    SimulationCase copy = list[static_cast<size_t>(row)];
    copy.openRocket = {};  // neither OpenRocket nor Loft flew the copy
    copy.loft = {};
    for (int n = 2;; ++n) {
        std::string name = copy.name + " (" + std::to_string(n) + ")";
        bool taken = false;
        for (const SimulationCase& c : list)
            taken = taken || c.name == name;
        if (!taken) {
            copy.name = name;
            break;
        }
    }
    const QString name = QString::fromStdString(copy.name);
    list.push_back(std::move(copy));
    doc_->undoStack()->push(new SetSimulationsCommand(doc_, list, doc_->design().activeSimulation,
                                                      tr("New simulation %1").arg(name)));
    table_->selectRow(static_cast<int>(list.size()) - 1);
}

void SimulationsPage::removeSelected()
{
    const int row = selectedRow();
    std::vector<SimulationCase> list = SetSimulationsCommand::currentList(doc_);
    if (row < 0 || list.size() < 2)
        return;
    const QString name = QString::fromStdString(list[static_cast<size_t>(row)].name);
    list.erase(list.begin() + row);
    int active = doc_->design().activeSimulation;
    if (row < active || active >= static_cast<int>(list.size()))
        active = std::max(0, active - 1);
    doc_->undoStack()->push(new SetSimulationsCommand(doc_, list, active, tr("Delete simulation %1").arg(name)));
}

void SimulationsPage::activateRow(int row)
{
    const Design& d = doc_->design();
    if (row < 0 || row >= static_cast<int>(d.simulations.size()) || row == d.activeSimulation)
        return;
    const QString name = QString::fromStdString(d.simulations[static_cast<size_t>(row)].name);
    doc_->undoStack()->push(new SetSimulationsCommand(doc_, SetSimulationsCommand::currentList(doc_), row,
                                                      tr("Make simulation %1 active").arg(name)));
}

bool SimulationsPage::renameRow(int row, const QString& name)
{
    std::vector<SimulationCase> list = SetSimulationsCommand::currentList(doc_);
    const std::string wanted = name.trimmed().toStdString();
    if (row < 0 || row >= static_cast<int>(list.size()) || wanted.empty())
        return false;
    for (size_t i = 0; i < list.size(); ++i)
        if (static_cast<int>(i) != row && list[i].name == wanted)
            return false;
    const QString old = QString::fromStdString(list[static_cast<size_t>(row)].name);
    if (old.toStdString() == wanted)
        return true;
    list[static_cast<size_t>(row)].name = wanted;  // its results go with it (SimulationCase::loft)
    doc_->undoStack()->push(new SetSimulationsCommand(doc_, list, doc_->design().activeSimulation,
                                                      tr("Rename simulation %1").arg(old)));
    return true;
}

void SimulationsPage::askRenameSelected()
{
    const int row = selectedRow();
    if (row < 0)
        return;
    bool ok = false;
    const QString current = QString::fromStdString(doc_->design().simulations[static_cast<size_t>(row)].name);
    const QString name = QInputDialog::getText(this, tr("Rename simulation"), tr("Name:"), QLineEdit::Normal,
                                               current, &ok);
    if (ok && !renameRow(row, name))
        QMessageBox::warning(this, tr("Rename simulation"),
                             tr("A simulation needs a name of its own; \"%1\" is empty or taken.").arg(name.trimmed()));
}

} // namespace loft::ui
