#include "motors/MotorBrowser.h"

#include "motors/MotorAssignment.h"
#include "motors/MotorFilterProxy.h"
#include "motors/MotorPreview.h"
#include "motors/MotorTableModel.h"
#include "motors/TubeMotors.h"

#include "commands/SetPropertyCommand.h"
#include "commands/SetTubeMotorCommand.h"
#include "model/Assembly.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSplitter>
#include <QTableView>
#include <QVBoxLayout>

#include <cmath>
#include <map>
#include <set>

namespace loft::ui {

namespace {
// Item data of the delay choices that are not a delay.
constexpr double kKeepDelay = -1, kPlugged = -2;

// The inner tube at `mount` when it can hold a motor of its own beside its stage's
// (TubeMotors.h); null for any other mount.
const InnerTube* ownMotorTube(const DesignDocument& doc, const ComponentPath& mount)
{
    const auto* t = dynamic_cast<const InnerTube*>(doc.component(mount));
    return t && whyNoOwnMotor(*t).isEmpty() ? t : nullptr;
}
} // namespace

MotorBrowser::MotorBrowser(DesignDocument* doc, const MotorLibrary* library, QWidget* parent,
                           const ComponentPath& mount)
    : QDialog(parent), doc_(doc), library_(library ? library : &MotorLibrary::bundled())
{
    setWindowTitle(tr("Motor library"));
    resize(1100, 650);
    model_ = new MotorTableModel(this);
    std::vector<const Motor*> motors;
    std::set<int> diameters;
    std::set<QString> makers;
    std::map<double, QString> classes;  // ordered by impulse
    for (const Motor& m : library_->motors()) {
        motors.push_back(&m);
        diameters.insert(static_cast<int>(std::lround(m.diameter_m * 1000)));
        if (!m.manufacturer.empty())
            makers.insert(QString::fromStdString(m.manufacturer));
        const QString c = QString::fromStdString(m.impulseClass());
        bool known = false;
        for (const auto& kv : classes)
            known = known || kv.second == c;
        if (!known)
            classes[m.totalImpulse_ns()] = c;
    }
    model_->setMotors(std::move(motors));
    proxy_ = new MotorFilterProxy(this);
    proxy_->setSourceModel(model_);

    search_ = new QLineEdit(this);
    search_->setPlaceholderText(tr("Search: K550, AeroTech J, 6026\u2026"));
    search_->setClearButtonEnabled(true);
    diameter_ = new QComboBox(this);
    diameter_->addItem(tr("Any diameter"), 0);
    for (int d : diameters)
        if (d > 0)
            diameter_->addItem(tr("%1 mm").arg(d), d);
    class_ = new QComboBox(this);
    class_->addItem(tr("Any class"), QString());
    for (const auto& kv : classes)
        class_->addItem(kv.second, kv.second);
    maker_ = new QComboBox(this);
    maker_->addItem(tr("Any manufacturer"), QString());
    for (const QString& m : makers)
        maker_->addItem(m, m);

    auto* filters = new QHBoxLayout;
    filters->addWidget(search_, 2);
    filters->addWidget(diameter_);
    filters->addWidget(class_);
    filters->addWidget(maker_, 1);
    fitsMount_ = new QCheckBox(tr("Fits the mount"), this);
    fitsMount_->setChecked(true);
    fitsMount_->setToolTip(tr("Only motors made for the chosen mount's bore; off: every diameter"));
    filters->addWidget(fitsMount_);

    table_ = new QTableView(this);
    table_->setModel(proxy_);
    table_->setSortingEnabled(true);
    table_->sortByColumn(MotorTableModel::TotalImpulse, Qt::AscendingOrder);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setAlternatingRowColors(true);

    preview_ = new MotorPreview(this);
    auto* split = new QSplitter(this);
    split->addWidget(table_);
    split->addWidget(preview_);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);

    mount_ = new QComboBox(this);
    fillMountCombo(mount_, doc->rocket(), mount);
    delay_ = new QComboBox(this);
    delay_->setToolTip(tr("The ejection delay of the motor (after burnout)"));
    fit_ = new QLabel(this);
    fit_->setStyleSheet(QStringLiteral("color: #c62828;"));
    fit_->setWordWrap(true);
    fit_->hide();
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Cancel, this);
    use_ = buttons->addButton(tr("Use motor"), QDialogButtonBox::AcceptRole);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* bottom = new QHBoxLayout;
    bottom->addWidget(new QLabel(tr("Motor mount"), this));
    bottom->addWidget(mount_, 1);
    bottom->addWidget(new QLabel(tr("Delay"), this));
    bottom->addWidget(delay_);
    bottom->addWidget(buttons);

    auto* l = new QVBoxLayout(this);
    l->addLayout(filters);
    l->addWidget(split, 1);
    if (library_->motors().empty()) {
        auto* warn = new QLabel(tr("The motor library is empty: %1")
                                    .arg(library_->warnings().empty() ? QString()
                                                                      : QString::fromStdString(library_->warnings().front().text())),
                                this);
        warn->setStyleSheet(QStringLiteral("color: #c62828;"));
        l->addWidget(warn);
    }
    l->addWidget(fit_);
    l->addLayout(bottom);

    connect(search_, &QLineEdit::textChanged, proxy_, &MotorFilterProxy::setSearch);
    connect(diameter_, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
            [this] { proxy_->setDiameterMm(diameter_->currentData().toInt()); });
    connect(class_, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
            [this] { proxy_->setImpulseClass(class_->currentData().toString()); });
    connect(maker_, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
            [this] { proxy_->setManufacturer(maker_->currentData().toString()); });
    connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this, &MotorBrowser::showSelected);
    connect(table_, &QTableView::doubleClicked, this, &MotorBrowser::accept);
    connect(fitsMount_, &QCheckBox::toggled, this, &MotorBrowser::applyMountFilter);
    connect(mount_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this] {
        applyMountFilter();
        showSelected();
    });
    applyMountFilter();

    // The chosen mount's motor, preselected (the same curve: digest, else id), shown even when it
    // does not fit the mount filter.
    if (const Motor* current = mountMotorOf(*doc, selectedMount(mount_)).motor) {
        for (int r = 0; r < model_->rowCount(); ++r) {
            const Motor* m = model_->motorAt(r);
            const bool same = !current->digest.empty() ? m->digest == current->digest
                                                       : m->id() == current->id() && m->sourceFile == current->sourceFile;
            if (!same)
                continue;
            QModelIndex i = proxy_->mapFromSource(model_->index(r, 0));
            if (!i.isValid()) {
                fitsMount_->setChecked(false);
                i = proxy_->mapFromSource(model_->index(r, 0));
            }
            if (i.isValid()) {
                selectRow(i.row());
                table_->scrollTo(i);
            }
            break;
        }
    }
    showSelected();
}

int MotorBrowser::visibleCount() const
{
    return proxy_->rowCount();
}

void MotorBrowser::selectRow(int proxyRow)
{
    table_->selectRow(proxyRow);
    table_->setCurrentIndex(proxy_->index(proxyRow, 0));
}

const Motor* MotorBrowser::selectedMotor() const
{
    const QModelIndex i = table_->currentIndex();
    return i.isValid() ? model_->motorAt(proxy_->mapToSource(i).row()) : nullptr;
}

void MotorBrowser::applyMountFilter()
{
    const Component* mount = doc_->component(selectedMount(mount_));
    const MotorMountInfo info = mount ? mountInfo(*mount) : MotorMountInfo{};
    proxy_->setMountBore(fitsMount_->isChecked() && info.found ? 2 * info.innerRadius_m : 0);
}

QString MotorBrowser::fitWarning() const
{
    const Motor* m = selectedMotor();
    const Component* mount = doc_->component(selectedMount(mount_));
    if (!m || !mount)
        return {};
    QStringList why;
    for (const std::string& p : motorFitProblems(mountInfo(*mount), m->diameter_m, m->length_m))
        why << QString::fromStdString(p);
    return why.join('\n');
}

void MotorBrowser::showSelected()
{
    const Motor* m = selectedMotor();
    preview_->setMotor(m);
    use_->setEnabled(m && mount_->count() > 0);
    const QString fit = fitWarning();
    fit_->setText(fit.isEmpty() ? QString() : tr("Does not fit: %1").arg(fit));
    fit_->setVisible(!fit.isEmpty());
    // The delays this motor is sold with, and "plugged" (no ejection charge, OpenRocket's "P");
    // the design's delay is kept when the motor lists none. Item data: the delay in s,
    // kKeepDelay or kPlugged.
    // Choosing a tube's own motor keeps that motor's delay; any other choice the stage's.
    const MountMotor now = mountMotorOf(*doc_, selectedMount(mount_));
    const InnerTube* own = ownMotorTubeChosen();
    const double current = own ? own->motor.ejectionDelay_s : now.delay_s;
    const bool plugged = own ? own->motor.plugged : now.plugged;
    delay_->clear();
    delay_->addItem(plugged ? tr("Keep plugged") : tr("Keep %1 s").arg(current), kKeepDelay);
    if (m)
        for (double d : m->delays_s) {
            if (d > 100)
                continue;  // beyond the delay's valid range: not a real delay
            delay_->addItem(tr("%1 s").arg(d), d);
            if (d == current && !plugged)
                delay_->setCurrentIndex(delay_->count() - 1);
        }
    delay_->addItem(tr("Plugged (no ejection charge)"), kPlugged);
    if (m && !plugged && m->plugged && m->delays_s.empty())
        delay_->setCurrentIndex(delay_->count() - 1);  // a motor sold plugged only
    else if (m && !m->delays_s.empty() && delay_->currentIndex() == 0 && !plugged) {
        // The design's delay is not one this motor has: propose the motor's first listed delay.
        delay_->setCurrentIndex(1);
    }
    delay_->setEnabled(delay_->count() > 1);
}

void MotorBrowser::setChooseOnly()
{
    chooseOnly_ = true;
    mount_->setEnabled(false);
    // A tube beside its stage's mount holds a motor of its own, not the stage's one preselected
    // above: the list starts filtered to the tube's bore, nothing selected.
    if (ownMotorTube(*doc_, selectedMount(mount_))) {
        fitsMount_->setChecked(true);
        table_->setCurrentIndex(QModelIndex());
        table_->clearSelection();
        showSelected();
    }
}

void MotorBrowser::accept()
{
    const Motor* m = selectedMotor();
    if (!m || mount_->count() == 0)
        return;
    const double delay = delay_->currentData().toDouble();
    std::optional<double> delay_s;
    std::optional<bool> plugged;
    if (delay == kPlugged) {
        plugged = true;
    } else if (delay >= 0) {
        delay_s = delay;
        plugged = false;
    }
    // Of several curves of one designation, the reference names the chosen one's source; a
    // design resolves references against the bundled library (ResolveMotor.h).
    const std::string ref = library_ == &MotorLibrary::bundled() ? library_->referenceOf(*m) : m->id();
    if (chooseOnly_)
        chosen_ = Choice{ref, delay_s, plugged};
    else if (const InnerTube* own = ownMotorTubeChosen())
        doc_->undoStack()->push(new SetTubeMotorCommand(
            doc_, selectedMount(mount_), withChosenMotor(own->motor, ref, delay_s, plugged),
            tr("Motor %1 in %2").arg(QString::fromStdString(m->designation), QString::fromStdString(own->name()))));
    else
        assignMotor(doc_, ref, selectedMount(mount_), QString::fromStdString(m->designation), nullptr, delay_s,
                    plugged);
    QDialog::accept();
}

const InnerTube* MotorBrowser::ownMotorTubeChosen() const
{
    const InnerTube* own = ownMotorTube(*doc_, selectedMount(mount_));
    return own && (chooseOnly_ || own->hasOwnMotor()) ? own : nullptr;
}

} // namespace loft::ui
