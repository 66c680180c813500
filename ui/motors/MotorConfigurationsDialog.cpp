#include "motors/MotorConfigurationsDialog.h"

#include "commands/SetConfigurationsCommand.h"
#include "editor/PropertyEditor.h"
#include "model/Assembly.h"
#include "model/MotorConfigurations.h"
#include "model/PodSet.h"
#include "model/RecoveryDevice.h"
#include "motor/Motor.h"
#include "motors/MotorBrowser.h"
#include "motors/TubeMotors.h"
#include "widgets/QuantityField.h"
#include "widgets/UnitSystem.h"

#include <QCheckBox>
#include <QColor>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QListWidget>
#include <QMenu>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace loft::ui {

namespace {

// A mount's own motor (as built) in the form of a configuration's entry: core's carriedMotor
// with no configuration, the one statement of what a mount carries.
loft::MountMotor ownMotor(const Component& c)
{
    if (c.type() == ComponentType::Stage)
        return carriedMotor(static_cast<const Stage&>(c), std::string());
    if (isInstanceSet(c.type()))
        return carriedMotor(static_cast<const PodSet&>(c), std::string());
    if (c.type() == ComponentType::InnerTube)
        return carriedMotor(static_cast<const InnerTube&>(c), std::string());
    return {};
}

// A new motor in an entry: the design's numbers described the previous one, and a reference
// names the curve.
void putMotor(loft::MountMotor& m, const std::string& motorRef)
{
    m.motorRef = motorRef;
    m.motorSettings = MotorSettings{};
    m.motor.reset();
}

MotorConfiguration* findMutable(Design& d, const std::string& name)
{
    for (MotorConfiguration& c : d.configurations)
        if (c.name == name)
            return &c;
    return nullptr;
}

QWidget* centred(QWidget* w)
{
    auto* box = new QWidget;
    auto* l = new QHBoxLayout(box);
    l->setContentsMargins(0, 0, 0, 0);
    l->addWidget(w, 0, Qt::AlignCenter);
    return box;
}

} // namespace

MotorConfigurationsDialog* MotorConfigurationsDialog::showFor(DesignDocument* doc, QWidget* parent)
{
    QWidget* window = parent ? parent->window() : nullptr;
    auto* dialog = window ? window->findChild<MotorConfigurationsDialog*>(QString(), Qt::FindDirectChildrenOnly)
                          : nullptr;
    if (!dialog)
        dialog = new MotorConfigurationsDialog(doc, window);
    dialog->show();
    dialog->raise();
    dialog->activateWindow();
    return dialog;
}

MotorConfigurationsDialog::MotorConfigurationsDialog(DesignDocument* doc, QWidget* parent)
    : QDialog(parent), doc_(doc)
{
    setWindowTitle(tr("Motor configurations"));
    setObjectName(QStringLiteral("motorConfigurations"));
    list_ = new QListWidget(this);
    list_->setObjectName(QStringLiteral("configurations"));
    list_->setMinimumWidth(160);
    list_->setMaximumWidth(260);
    add_ = new QPushButton(tr("Add\u2026"), this);
    rename_ = new QPushButton(tr("Rename\u2026"), this);
    duplicate_ = new QPushButton(tr("Duplicate\u2026"), this);
    remove_ = new QPushButton(tr("Remove"), this);
    auto* left = new QVBoxLayout;
    left->addWidget(new QLabel(tr("Configurations"), this));
    left->addWidget(list_, 1);
    auto* listButtons = new QHBoxLayout;
    for (QPushButton* b : {add_, rename_, duplicate_, remove_})
        listButtons->addWidget(b);
    left->addLayout(listButtons);

    heading_ = new QLabel(this);
    heading_->setWordWrap(true);
    message_ = new QLabel(this);
    message_->setWordWrap(true);
    message_->setStyleSheet(QStringLiteral("color: #c62828"));
    message_->hide();
    table_ = new QTableWidget(0, ColumnCount, this);
    table_->setHorizontalHeaderLabels({tr("Mount"), tr("Flies"), tr("Motor"), tr("Ejection delay"), tr("Plugged"),
                                       tr("Ignition"), tr("Ignition delay"), tr("Separates / deploys"),
                                       tr("Delay"), tr("Altitude")});
    table_->setSelectionMode(QAbstractItemView::NoSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    auto* right = new QVBoxLayout;
    right->addWidget(heading_);
    right->addWidget(table_, 1);
    right->addWidget(message_);

    auto* body = new QHBoxLayout;
    body->addLayout(left, 0);
    body->addLayout(right, 1);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    auto* l = new QVBoxLayout(this);
    l->addLayout(body, 1);
    l->addWidget(buttons);
    resize(1580, 440);  // every column in sight on a 1600-pixel screen

    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(add_, &QPushButton::clicked, this, [this] { askName(tr("Add motor configuration"), false); });
    connect(duplicate_, &QPushButton::clicked, this, [this] { askName(tr("Duplicate motor configuration"), true); });
    connect(rename_, &QPushButton::clicked, this, [this] {
        bool ok = false;
        const QString name = QInputDialog::getText(this, tr("Rename motor configuration"), tr("Name:"),
                                                   QLineEdit::Normal, selectedConfiguration(), &ok);
        if (ok)
            renameSelected(name);
    });
    connect(remove_, &QPushButton::clicked, this, &MotorConfigurationsDialog::removeSelected);
    connect(list_, &QListWidget::currentRowChanged, this, [this] { refreshTable(); });
    connect(doc_, &DesignDocument::changed, this, &MotorConfigurationsDialog::refresh);
    refresh();
}

QString MotorConfigurationsDialog::message() const
{
    return message_->text();
}

bool MotorConfigurationsDialog::refuse(const QString& why)
{
    message_->setText(why);
    message_->setVisible(!why.isEmpty());
    return false;
}

QString MotorConfigurationsDialog::selectedConfiguration() const
{
    const QListWidgetItem* item = list_->currentItem();
    return item ? item->text() : QString();
}

bool MotorConfigurationsDialog::selectConfiguration(const QString& name)
{
    const auto found = list_->findItems(name, Qt::MatchExactly);
    if (found.isEmpty())
        return false;
    list_->setCurrentItem(found.front());
    return true;
}

void MotorConfigurationsDialog::askName(const QString& title, bool duplicate)
{
    bool ok = false;
    const QString proposed = duplicate ? tr("%1 (copy)").arg(selectedConfiguration())
                                       : tr("Configuration %1").arg(doc_->design().configurations.size() + 1);
    const QString name = QInputDialog::getText(this, title, tr("Name:"), QLineEdit::Normal, proposed, &ok);
    if (!ok)
        return;
    if (duplicate)
        duplicateSelected(name);
    else
        addConfiguration(name);
}

namespace {
// Why `name` cannot name a new configuration of `d`; empty if it can.
QString nameProblem(const Design& d, const std::string& name)
{
    if (name.empty())
        return QObject::tr("A motor configuration needs a name.");
    if (findConfiguration(d, name))
        return QObject::tr("There is a motor configuration named '%1' already.").arg(QString::fromStdString(name));
    return {};
}
} // namespace

bool MotorConfigurationsDialog::addConfiguration(const QString& name)
{
    const std::string n = name.trimmed().toStdString();
    if (const QString why = nameProblem(doc_->design(), n); !why.isEmpty())
        return refuse(why);
    refuse({});
    editConfigurations(doc_, tr("Add motor configuration %1").arg(QString::fromStdString(n)), [&](Design& d) {
        d.configurations.push_back({n, {}});
        return true;
    });
    return selectConfiguration(QString::fromStdString(n));
}

bool MotorConfigurationsDialog::duplicateSelected(const QString& name)
{
    const std::string from = selectedConfiguration().toStdString();
    const std::string n = name.trimmed().toStdString();
    const MotorConfiguration* source = findConfiguration(doc_->design(), from);
    if (!source)
        return refuse(tr("Choose the configuration to duplicate."));
    if (const QString why = nameProblem(doc_->design(), n); !why.isEmpty())
        return refuse(why);
    refuse({});
    editConfigurations(doc_, tr("Duplicate motor configuration %1 as %2")
                                 .arg(QString::fromStdString(from), QString::fromStdString(n)),
                       [&](Design& d) {
                           MotorConfiguration copy = *findConfiguration(d, from);
                           copy.name = n;
                           d.configurations.push_back(copy);
                           // Every part's entries for it: motors, separations, deployments.
                           const auto copyEntry = [&](auto* entries) {
                               if (!entries)
                                   return;
                               const auto it = entries->find(from);
                               if (it != entries->end())
                                   (*entries)[n] = it->second;
                           };
                           d.rocket->visitMutable([&](Component& c) {
                               copyEntry(configurationMotorsOf(&c));
                               copyEntry(configurationSeparationsOf(&c));
                               copyEntry(configurationDeploymentsOf(&c));
                           });
                           return true;
                       });
    return selectConfiguration(QString::fromStdString(n));
}

bool MotorConfigurationsDialog::renameSelected(const QString& name)
{
    const std::string from = selectedConfiguration().toStdString();
    const std::string to = name.trimmed().toStdString();
    if (!findConfiguration(doc_->design(), from))
        return refuse(tr("Choose the configuration to rename."));
    if (to == from)
        return refuse({});
    if (const QString why = nameProblem(doc_->design(), to); !why.isEmpty())
        return refuse(why);
    refuse({});
    const bool done = editConfigurations(
        doc_, tr("Rename motor configuration %1 to %2").arg(QString::fromStdString(from), QString::fromStdString(to)),
        [&](Design& d) { return renameConfiguration(d, from, to); });
    if (done)
        selectConfiguration(QString::fromStdString(to));
    return done;
}

bool MotorConfigurationsDialog::removeSelected()
{
    const std::string name = selectedConfiguration().toStdString();
    const int row = list_->currentRow();
    refuse({});
    const bool done = editConfigurations(doc_, tr("Remove motor configuration %1").arg(QString::fromStdString(name)),
                                         [&](Design& d) { return removeConfiguration(d, name); });
    if (done && list_->count() > 0)
        list_->setCurrentRow(std::min(row, list_->count() - 1));
    return done;
}

void MotorConfigurationsDialog::refresh()
{
    const QString selected = selectedConfiguration();
    const Design& d = doc_->design();
    {
        const QSignalBlocker block(list_);
        list_->clear();
        for (const MotorConfiguration& c : d.configurations)
            list_->addItem(QString::fromStdString(c.name));
        if (!selectConfiguration(selected) && list_->count() > 0)
            list_->setCurrentRow(0);
    }
    // The rows: every stage, every pod or booster set that holds a mount, every inner tube that
    // may hold a motor of its own (TubeMotors.h) and every recovery device, in tree order.
    rows_.clear();
    d.rocket->visit([&](const Component& c) {
        const bool stage = c.type() == ComponentType::Stage;
        if (c.type() == ComponentType::InnerTube) {
            if (!offersOwnMotor(static_cast<const InnerTube&>(c)))
                return;
            Row r;
            r.path = r.mount = pathOf(c);
            r.tube = r.hasMount = true;
            rows_.push_back(r);
            return;
        }
        if (dynamic_cast<const RecoveryDevice*>(&c)) {
            Row r;
            r.path = pathOf(c);
            r.recovery = true;
            rows_.push_back(r);
            return;
        }
        if (!stage && !isInstanceSet(c.type()))
            return;
        const MotorMountInfo mount = findMotorMount(c);
        if (!stage && !mount.found)
            return;
        Row r;
        r.path = pathOf(c);
        r.stage = stage;
        r.booster = c.type() == ComponentType::BoosterSet;
        r.hasMount = mount.found && mount.tube;
        if (r.hasMount)
            r.mount = pathOf(*mount.tube);
        rows_.push_back(r);
    });
    refreshTable();
}

ComponentPath MotorConfigurationsDialog::rowPath(int row) const
{
    return row >= 0 && row < rowCount() ? rows_[static_cast<size_t>(row)].path : ComponentPath{};
}

int MotorConfigurationsDialog::rowOf(const ComponentPath& part) const
{
    for (int r = 0; r < rowCount(); ++r)
        if (rows_[static_cast<size_t>(r)].path == part)
            return r;
    return -1;
}

int MotorConfigurationsDialog::aftFlyingStage() const
{
    const MotorConfiguration* c = findConfiguration(doc_->design(), selectedConfiguration().toStdString());
    const Rocket& rocket = doc_->rocket();
    for (int i = static_cast<int>(rocket.childCount()) - 1; i >= 0; --i)
        if (!c || c->isStageActive(rocket.children()[static_cast<size_t>(i)]->name()))
            return i;
    return -1;
}

bool MotorConfigurationsDialog::rowEditable(int row) const
{
    if (row < 0 || row >= rowCount())
        return false;
    const Row& r = rows_[static_cast<size_t>(row)];
    const MotorConfiguration* c = findConfiguration(doc_->design(), selectedConfiguration().toStdString());
    if (!c || !r.hasMount)
        return false;
    const int stage = r.path.front();
    const Component* s = doc_->component({stage});
    if (!s || !c->isStageActive(s->name()))
        return false;  // a stage that does not fly, or a set in one
    return !(r.stage && stage == aftFlyingStage());  // the simulation's motor
}

std::optional<loft::MountMotor> MotorConfigurationsDialog::entry(int row) const
{
    const Component* c = doc_->component(rowPath(row));
    const auto* motors = configurationMotorsOf(c);
    if (!motors)
        return std::nullopt;
    const auto it = motors->find(selectedConfiguration().toStdString());
    if (it == motors->end())
        return std::nullopt;
    return it->second;
}

void MotorConfigurationsDialog::refreshTable()
{
    const QString name = selectedConfiguration();
    const bool any = !name.isEmpty();
    rename_->setEnabled(any);
    duplicate_->setEnabled(any);
    remove_->setEnabled(any);
    heading_->setText(any ? tr("In <b>%1</b>: each mount's motor (\u201cas built\u201d: the mount's own), "
                               "whether each stage flies, how it separates and how each recovery device "
                               "deploys.")
                                .arg(name.toHtmlEscaped())
                          : tr("No motor configurations: every simulation flies the design as built. "
                               "Add one to switch stages off or give mounts other motors."));
    table_->setRowCount(any ? rowCount() : 0);
    if (any)
        for (int r = 0; r < rowCount(); ++r)
            fillRow(r);
}

void MotorConfigurationsDialog::fillRow(int r)
{
    const Row& row = rows_[static_cast<size_t>(r)];
    const Design& d = doc_->design();
    const Component* part = doc_->component(row.path);
    const MotorConfiguration* config = findConfiguration(d, selectedConfiguration().toStdString());
    if (!part || !config)
        return;
    for (int col = 0; col < ColumnCount; ++col)
        table_->removeCellWidget(r, col);
    auto setText = [&](int col, const QString& text, const QString& tip = {}) {
        auto* item = new QTableWidgetItem(text);
        item->setToolTip(tip);
        item->setForeground(col == MountCol ? palette().color(QPalette::Text)
                                            : palette().color(QPalette::Disabled, QPalette::Text));
        table_->setItem(r, col, item);
    };
    const Component* mount = row.hasMount ? doc_->component(row.mount) : nullptr;
    const QString partName = QString::fromStdString(part->name());
    const auto* tube = row.tube ? static_cast<const InnerTube*>(part) : nullptr;
    const size_t copies = tube ? tube->clusterOffsets().size() : 1;
    setText(MountCol, copies > 1 ? tr("%1 (cluster of %2: one motor per tube)").arg(partName).arg(copies)
                      : row.recovery || row.tube ? partName
                      : mount ? tr("%1 \u2014 %2").arg(partName, QString::fromStdString(mount->name()))
                              : tr("%1 (no motor mount)").arg(partName),
            tube ? tr("An inner tube beside its stage's mount, with a motor of its own") : QString());
    // Indented once per stage or set holding it: a set under its stage, a device under its set.
    int depth = 0;
    for (const Component* p = part->parent(); p && p->type() != ComponentType::Rocket; p = p->parent())
        depth += p->type() == ComponentType::Stage || isInstanceSet(p->type()) ? 1 : 0;
    table_->item(r, MountCol)->setText(QString(4 * depth, ' ') + table_->item(r, MountCol)->text());

    // Flies: a stage's switch.
    const Component* stage = doc_->component({row.path.front()});
    const bool stageFlies = stage && config->isStageActive(stage->name());
    if (row.stage) {
        auto* flies = new QCheckBox;
        flies->setChecked(stageFlies);
        flies->setToolTip(tr("Whether this stage flies in this configuration"));
        connect(flies, &QCheckBox::toggled, this, [this, r](bool on) { setFlies(r, on); });
        table_->setItem(r, FliesCol, new QTableWidgetItem);
        table_->setCellWidget(r, FliesCol, centred(flies));
    } else {
        setText(FliesCol, QString());
    }
    fillRule(r);
    if (row.recovery) {
        for (int col : {MotorCol, DelayCol, PluggedCol, IgnitionCol, IgnitionDelayCol})
            setText(col, QString());
        return;
    }

    const std::optional<loft::MountMotor> own = entry(r);
    const loft::MountMotor shown = own ? *own : ownMotor(*part);
    const bool editable = rowEditable(r);
    if (row.stage && row.path.front() == aftFlyingStage()) {
        const QString motor = doc_->motor()                     ? QString::fromStdString(doc_->motor()->designation)
                              : d.motor || !d.motorRef.empty() ? mountMotorText({d.motorRef, {}, d.motor})
                                                               : tr("none");
        setText(MotorCol, tr("the simulation's motor: %1").arg(motor),
                tr("The aft-most stage that flies burns the simulation's motor (Motor menu, Simulations tab)"));
        // A configuration that switches the lower stages off puts that motor in this stage's mount.
        QStringList why;
        if (const Motor* m = doc_->motor(); m && mount)
            for (const std::string& p : motorFitProblems(mountInfo(*mount), m->diameter_m, m->length_m))
                why << QString::fromStdString(p);
        if (!why.isEmpty()) {
            QTableWidgetItem* item = table_->item(r, MotorCol);
            item->setText(item->text() + tr(" \u2014 does not fit"));
            item->setToolTip(why.join('\n'));
            item->setForeground(QColor(0xe6, 0x51, 0x00));
        }
        for (int col : {DelayCol, PluggedCol, IgnitionCol, IgnitionDelayCol})
            setText(col, col == IgnitionCol ? tr("launch") : tr("simulation's"));
        return;
    }
    if (!editable) {
        const QString why = !stageFlies   ? tr("Does not fly in this configuration")
                            : !row.hasMount ? tr("No tube in this stage holds a motor")
                                            : QString();
        setText(MotorCol, !stageFlies ? tr("does not fly") : !row.hasMount ? QStringLiteral("\u2014") : mountMotorText(shown),
                why);
        for (int col : {DelayCol, PluggedCol, IgnitionCol, IgnitionDelayCol})
            setText(col, QStringLiteral("\u2014"), why);
        return;
    }

    auto* motor = new QPushButton(own ? mountMotorText(shown) : tr("as built: %1").arg(mountMotorText(shown)));
    motor->setObjectName(QStringLiteral("motorButton"));
    motor->setToolTip(tr("This mount's motor in this configuration: one from the library (filtered to "
                         "the mount's bore), none, or the mount's own (as built)")
                      + (shown.motorRef.empty() ? QString() : QStringLiteral("\n") + QString::fromStdString(shown.motorRef)));
    auto* menu = new QMenu(motor);
    menu->addAction(tr("Choose from the library\u2026"), this, [this, r] { chooseMotor(r); });
    menu->addAction(tr("Empty (no motor)"), this, [this, r] { setMotor(r, std::string()); });
    menu->addAction(tr("As built (the mount's own motor)"), this, [this, r] { setAsBuilt(r); });
    motor->setMenu(menu);
    table_->setItem(r, MotorCol, new QTableWidgetItem);
    table_->setCellWidget(r, MotorCol, motor);

    // A pod set's motor has no ejection charge here. A tube's own motor takes its numbers' ranges
    // from its stage's fields of the same names (docs/design-format.md).
    const bool hasDelay = row.stage || row.booster || row.tube;
    const Component& numbers = row.tube ? *stage : *part;
    if (hasDelay) {
        // The range of the part's own motor_delay.
        const PropertySpec& spec = numbers.props().specs()[row.booster ? int(BoosterSet::MotorDelayP) : int(Stage::MotorDelayP)];
        auto* delay = new QDoubleSpinBox;
        delay->setRange(spec.min, spec.max);
        delay->setDecimals(1);
        delay->setSuffix(tr(" s"));
        delay->setValue(shown.ejectionDelay_s);
        delay->setEnabled(!shown.plugged);
        connect(delay, &QDoubleSpinBox::editingFinished, this, [this, r, delay] {
            if (const auto now = entry(r); !now || now->ejectionDelay_s != delay->value())
                setDelay(r, delay->value());
        });
        table_->setItem(r, DelayCol, new QTableWidgetItem);
        table_->setCellWidget(r, DelayCol, delay);
        auto* plugged = new QCheckBox;
        plugged->setChecked(shown.plugged);
        plugged->setToolTip(tr("No ejection charge"));
        connect(plugged, &QCheckBox::toggled, this, [this, r](bool on) { setPlugged(r, on); });
        table_->setItem(r, PluggedCol, new QTableWidgetItem);
        table_->setCellWidget(r, PluggedCol, centred(plugged));
    } else {
        setText(DelayCol, QStringLiteral("\u2014"));
        setText(PluggedCol, QStringLiteral("\u2014"));
    }
    if (row.stage || row.tube) {
        auto* event = new QComboBox;
        const auto& specs = numbers.props().specs();
        for (const std::string& choice : specs[Stage::IgnitionEventP].choices)
            event->addItem(prettyChoice(choice));
        event->setCurrentIndex(static_cast<int>(shown.ignitionEvent));
        auto* delay = new QDoubleSpinBox;
        delay->setRange(specs[Stage::IgnitionDelayP].min, specs[Stage::IgnitionDelayP].max);
        delay->setDecimals(1);
        delay->setSuffix(tr(" s"));
        delay->setValue(shown.ignitionDelay_s);
        connect(event, QOverload<int>::of(&QComboBox::activated), this,
                [this, r, delay](int e) { setIgnition(r, e, delay->value()); });
        connect(delay, &QDoubleSpinBox::editingFinished, this, [this, r, event, delay] {
            if (const auto now = entry(r); !now || now->ignitionDelay_s != delay->value())
                setIgnition(r, event->currentIndex(), delay->value());
        });
        table_->setItem(r, IgnitionCol, new QTableWidgetItem);
        table_->setCellWidget(r, IgnitionCol, event);
        table_->setItem(r, IgnitionDelayCol, new QTableWidgetItem);
        table_->setCellWidget(r, IgnitionDelayCol, delay);
    } else {
        setText(IgnitionCol, row.booster ? tr("launch") : tr("with its stage"));
        setText(IgnitionDelayCol, QStringLiteral("\u2014"));
    }
}

bool MotorConfigurationsDialog::flies(const ComponentPath& path) const
{
    const MotorConfiguration* c = findConfiguration(doc_->design(), selectedConfiguration().toStdString());
    if (!c)
        return false;
    for (const Component* p = doc_->component(path); p; p = p->parent())
        if ((p->type() == ComponentType::Stage || p->type() == ComponentType::BoosterSet) && !c->isStageActive(p->name()))
            return false;
    return true;
}

std::optional<MotorConfigurationsDialog::RuleView> MotorConfigurationsDialog::ruleView(int row) const
{
    if (row < 0 || row >= rowCount())
        return std::nullopt;
    const Row& r = rows_[static_cast<size_t>(row)];
    const Component* part = doc_->component(r.path);
    const std::string name = selectedConfiguration().toStdString();
    if (!part || !findConfiguration(doc_->design(), name) || !flies(r.path))
        return std::nullopt;
    if (r.recovery) {
        const Deployment d = deploymentOf(static_cast<const RecoveryDevice&>(*part), name);
        return RuleView{RecoveryDevice::DeployEventP, RecoveryDevice::DeployDelay, RecoveryDevice::DeployAltitude,
                        static_cast<int>(d.event), d.delay_s, d.altitude_m};
    }
    if (r.stage && r.path.front() > 0) {
        const SeparationRule s = separationRule(static_cast<const Stage&>(*part), name);
        return RuleView{Stage::SeparationEventP, Stage::SeparationDelayP, -1, static_cast<int>(s.event), s.delay_s, 0};
    }
    if (part->type() == ComponentType::BoosterSet) {
        const SeparationRule s = separationRule(static_cast<const BoosterSet&>(*part), name);
        return RuleView{BoosterSet::SeparationEventP, BoosterSet::SeparationDelayP, -1, static_cast<int>(s.event),
                        s.delay_s, 0};
    }
    return std::nullopt;
}

bool MotorConfigurationsDialog::acceptsRule(int row, bool deployment, int event, double delay_s, double altitude_m) const
{
    const std::optional<RuleView> rule = ruleView(row);
    if (!rule || rows_[static_cast<size_t>(row)].recovery != deployment)
        return false;
    const PropertySet& props = doc_->component(rowPath(row))->props();
    return props.validate(rule->eventP, event).empty() && props.validate(rule->delayP, delay_s).empty()
           && (rule->altitudeP < 0 || props.validate(rule->altitudeP, altitude_m).empty());
}

// The row's rule columns: an event and a delay for a stage below the uppermost and for a booster
// set (their separation), the same and an altitude for a recovery device (its deployment), when
// the part flies; a dash for any other.
void MotorConfigurationsDialog::fillRule(int r)
{
    const std::optional<RuleView> rule = ruleView(r);
    const Row& row = rows_[static_cast<size_t>(r)];
    auto dash = [&](int col, const QString& tip) {
        auto* item = new QTableWidgetItem(QStringLiteral("\u2014"));
        item->setForeground(palette().color(QPalette::Disabled, QPalette::Text));
        item->setToolTip(tip);
        table_->setItem(r, col, item);
    };
    if (!rule) {
        const QString why = !flies(row.path) ? tr("Does not fly in this configuration")
                            : row.stage      ? tr("The uppermost stage does not separate")
                                             : QString();
        for (int col : {SeparationCol, SeparationDelayCol, DeployAltitudeCol})
            dash(col, why);
        return;
    }
    const auto& specs = doc_->component(row.path)->props().specs();
    const auto spec = [&specs](int index) -> const PropertySpec& { return specs[static_cast<size_t>(index)]; };
    auto* event = new QComboBox;
    for (const std::string& choice : spec(rule->eventP).choices)
        event->addItem(prettyChoice(choice));
    event->setCurrentIndex(rule->event);
    event->setToolTip(row.recovery ? tr("When it deploys in this configuration")
                                   : tr("What separates it from the stack above in this configuration"));
    auto* delay = new QDoubleSpinBox;
    delay->setRange(spec(rule->delayP).min, spec(rule->delayP).max);
    delay->setDecimals(1);
    delay->setSuffix(tr(" s"));
    delay->setValue(rule->delay_s);
    QuantityField* altitude = nullptr;
    if (rule->altitudeP >= 0) {
        altitude = new QuantityField;
        altitude->setUnit(UnitSystem::instance().unitFor(spec(rule->altitudeP)));
        const int altitudeP = rule->altitudeP;
        const PropertySet* props = &doc_->component(row.path)->props();
        altitude->setValidator([props, altitudeP](double si) { return QString::fromStdString(props->validate(altitudeP, si)); });
        altitude->setValue(rule->altitude_m);
        altitude->setEnabled(rule->event == static_cast<int>(DeployEvent::Altitude));
        altitude->setToolTip(QString::fromStdString(spec(rule->altitudeP).help));
    }
    // Every widget edits the whole rule: the other two as they are shown.
    const auto apply = [this, r, event, delay, altitude](int e, double delay_s, std::optional<double> altitude_m) {
        const double a = altitude_m ? *altitude_m : altitude ? altitude->value() : 0.0;
        if (rows_[static_cast<size_t>(r)].recovery)
            setDeployment(r, e, a, delay_s);
        else
            setSeparation(r, e, delay_s);
    };
    connect(event, QOverload<int>::of(&QComboBox::activated), this,
            [apply, delay](int e) { apply(e, delay->value(), std::nullopt); });
    connect(delay, &QDoubleSpinBox::editingFinished, this,
            [apply, event, delay] { apply(event->currentIndex(), delay->value(), std::nullopt); });
    table_->setItem(r, SeparationCol, new QTableWidgetItem);
    table_->setCellWidget(r, SeparationCol, event);
    table_->setItem(r, SeparationDelayCol, new QTableWidgetItem);
    table_->setCellWidget(r, SeparationDelayCol, delay);
    if (altitude) {
        connect(altitude, &QuantityField::committed, this,
                [apply, event, delay](double si) { apply(event->currentIndex(), delay->value(), si); });
        table_->setItem(r, DeployAltitudeCol, new QTableWidgetItem);
        table_->setCellWidget(r, DeployAltitudeCol, altitude);
    } else {
        dash(DeployAltitudeCol, row.recovery ? QString() : tr("Only a recovery device deploys at an altitude"));
    }
}

namespace {

// Puts `wanted` as the rule of the part at `path` in configuration `name`, one undo step named
// `text`: an entry in the map `rulesOf` gives for that part, or none when it is the part's own
// rule (as built). False (no step) when it is the rule already.
template <class Rule, class RulesOf>
bool putRule(DesignDocument* doc, const ComponentPath& path, const std::string& name, const Rule& wanted,
             const Rule& now, const Rule& own, const QString& text, RulesOf rulesOf)
{
    if (wanted == now)
        return false;
    return editConfigurations(doc, text, [&](Design& d) {
        auto* rules = rulesOf(componentAt(*d.rocket, path));
        if (!rules)
            return false;
        if (wanted == own)
            rules->erase(name);  // the part's own rule: as built
        else
            (*rules)[name] = wanted;
        return true;
    });
}

SeparationRule separationOf(const Component& part, const std::string& name)
{
    return part.type() == ComponentType::Stage ? separationRule(static_cast<const Stage&>(part), name)
                                               : separationRule(static_cast<const BoosterSet&>(part), name);
}

} // namespace

bool MotorConfigurationsDialog::setSeparation(int row, int separationEvent, double delay_s)
{
    if (!acceptsRule(row, false, separationEvent, delay_s, 0))
        return false;
    const Component& part = *doc_->component(rowPath(row));
    const std::string name = selectedConfiguration().toStdString();
    const SeparationRule wanted{static_cast<SeparationEvent>(separationEvent), delay_s};
    refuse({});
    return putRule(doc_, rowPath(row), name, wanted, separationOf(part, name), separationOf(part, std::string()),
                   tr("Separation of %1 in %2").arg(QString::fromStdString(part.name()), selectedConfiguration()),
                   configurationSeparationsOf);
}

bool MotorConfigurationsDialog::setDeployment(int row, int deployEvent, double altitude_m, double delay_s)
{
    if (!acceptsRule(row, true, deployEvent, delay_s, altitude_m))
        return false;
    const auto& part = static_cast<const RecoveryDevice&>(*doc_->component(rowPath(row)));
    const std::string name = selectedConfiguration().toStdString();
    const Deployment wanted{static_cast<DeployEvent>(deployEvent), altitude_m, delay_s};
    refuse({});
    return putRule(doc_, rowPath(row), name, wanted, deploymentOf(part, name), deploymentOf(part, std::string()),
                   tr("Deployment of %1 in %2").arg(QString::fromStdString(part.name()), selectedConfiguration()),
                   configurationDeploymentsOf);
}

void MotorConfigurationsDialog::chooseMotor(int row)
{
    if (!rowEditable(row))
        return;
    MotorBrowser browser(doc_, nullptr, this, rows_[static_cast<size_t>(row)].mount);
    browser.setChooseOnly();
    if (browser.exec() != QDialog::Accepted || !browser.chosen())
        return;
    const MotorBrowser::Choice choice = *browser.chosen();
    changeEntry(row, tr("Motor %1 in %3 in %4").arg(QString::fromStdString(choice.motorRef)),
                [&](loft::MountMotor& m) {
                    putMotor(m, choice.motorRef);
                    if (choice.delay_s)
                        m.ejectionDelay_s = *choice.delay_s;
                    if (choice.plugged)
                        m.plugged = *choice.plugged;
                });
}

bool MotorConfigurationsDialog::setEntry(int row, const std::optional<loft::MountMotor>& m, const QString& text)
{
    if (!rowEditable(row))
        return refuse(tr("This row takes no motor in this configuration."));
    refuse({});
    const ComponentPath path = rowPath(row);
    const std::string name = selectedConfiguration().toStdString();
    return editConfigurations(doc_, text, [&](Design& d) {
        auto* motors = configurationMotorsOf(componentAt(*d.rocket, path));
        if (!motors)
            return false;
        if (m)
            (*motors)[name] = *m;
        else
            return motors->erase(name) > 0;
        return true;
    });
}

bool MotorConfigurationsDialog::changeEntry(int row, const QString& text,
                                            const std::function<void(loft::MountMotor&)>& change)
{
    const Component* part = doc_->component(rowPath(row));
    if (!part)
        return false;
    loft::MountMotor m = entry(row).value_or(ownMotor(*part));
    change(m);
    return setEntry(row, m, text.arg(QString::fromStdString(part->name()), selectedConfiguration()));
}

bool MotorConfigurationsDialog::setMotor(int row, const std::string& motorRef)
{
    return changeEntry(row,
                       motorRef.empty() ? tr("No motor in %1 in %2")
                                        : tr("Motor %1 in %3 in %4").arg(QString::fromStdString(motorRef)),
                       [&](loft::MountMotor& m) { putMotor(m, motorRef); });
}

bool MotorConfigurationsDialog::setAsBuilt(int row)
{
    const Component* part = doc_->component(rowPath(row));
    if (!part)
        return false;
    return setEntry(row, std::nullopt,
                    tr("%1 as built in %2").arg(QString::fromStdString(part->name()), selectedConfiguration()));
}

bool MotorConfigurationsDialog::setDelay(int row, double delay_s)
{
    return changeEntry(row, tr("Ejection delay of %1 in %2"),
                       [&](loft::MountMotor& m) { m.ejectionDelay_s = delay_s; });
}

bool MotorConfigurationsDialog::setPlugged(int row, bool plugged)
{
    return changeEntry(row, tr("Plugging of %1 in %2"), [&](loft::MountMotor& m) { m.plugged = plugged; });
}

bool MotorConfigurationsDialog::setIgnition(int row, int ignitionEvent, double delay_s)
{
    const Component* part = doc_->component(rowPath(row));
    if (!part || (part->type() != ComponentType::Stage && !rows_[static_cast<size_t>(row)].tube) || ignitionEvent < 0
        || ignitionEvent > static_cast<int>(IgnitionEvent::Never))
        return false;
    return changeEntry(row, tr("Ignition of %1 in %2"), [&](loft::MountMotor& m) {
        m.ignitionEvent = static_cast<IgnitionEvent>(ignitionEvent);
        m.ignitionDelay_s = delay_s;
    });
}

bool MotorConfigurationsDialog::setFlies(int row, bool flies)
{
    if (row < 0 || row >= rowCount() || !rows_[static_cast<size_t>(row)].stage)
        return false;
    const std::string name = selectedConfiguration().toStdString();
    const Component* stage = doc_->component(rowPath(row));
    const MotorConfiguration* c = findConfiguration(doc_->design(), name);
    if (!c || !stage || c->isStageActive(stage->name()) == flies)
        return false;
    if (!flies) {
        int flying = 0;
        for (const auto& s : doc_->rocket().children())
            flying += c->isStageActive(s->name()) ? 1 : 0;
        if (flying <= 1) {
            refreshTable();  // the box goes back on
            return refuse(tr("At least one stage must fly."));
        }
    }
    refuse({});
    const std::string stageName = stage->name();
    return editConfigurations(doc_,
                              (flies ? tr("%1 flies in %2") : tr("%1 does not fly in %2"))
                                  .arg(QString::fromStdString(stageName), QString::fromStdString(name)),
                              [&](Design& d) {
                                  MotorConfiguration* m = findMutable(d, name);
                                  auto& off = m->inactiveStages;
                                  if (flies)
                                      off.erase(std::remove(off.begin(), off.end(), stageName), off.end());
                                  else
                                      off.push_back(stageName);
                                  return true;
                              });
}

} // namespace loft::ui
