#include "editor/ComponentActions.h"

#include "editor/ComponentIcons.h"
#include "commands/AddComponentCommand.h"
#include "commands/MoveComponentCommand.h"
#include "commands/RemoveComponentCommand.h"
#include "model/BodyTube.h"
#include "model/NoseCone.h"
#include "model/PodSet.h"
#include "model/Transition.h"
#include "util/InputError.h"

#include <QMenu>
#include <QToolBar>
#include <QToolButton>

namespace loft::ui {

namespace {
using T = ComponentType;

const std::vector<ComponentType>& typesInOrder()
{
    static const std::vector<ComponentType> t{
        T::Stage, T::NoseCone, T::BodyTube, T::Transition,
        T::TrapezoidalFinSet, T::EllipticalFinSet, T::FreeformFinSet, T::TubeFinSet, T::LaunchLug, T::RailButton,
        T::InnerTube, T::CenteringRing, T::Bulkhead, T::MassComponent, T::Parachute, T::Streamer,
        T::PodSet, T::BoosterSet};
    return t;
}

// The toolbar's label under the icon: short, so that the toolbar fits a 1024 px window (the
// menus and tooltips keep the full name).
QString shortLabel(ComponentType t)
{
    switch (t) {
    case T::NoseCone: return QObject::tr("Nose");
    case T::BodyTube: return QObject::tr("Tube");
    case T::Transition: return QObject::tr("Transition");
    case T::TrapezoidalFinSet: return QObject::tr("Fins");
    case T::EllipticalFinSet: return QObject::tr("Elliptic");
    case T::FreeformFinSet: return QObject::tr("Free-form");
    case T::TubeFinSet: return QObject::tr("Tube fins");
    case T::LaunchLug: return QObject::tr("Lug");
    case T::RailButton: return QObject::tr("Button");
    case T::InnerTube: return QObject::tr("Inner tube");
    case T::CenteringRing: return QObject::tr("Ring");
    case T::MassComponent: return QObject::tr("Mass");
    case T::Parachute: return QObject::tr("Chute");
    case T::Stage: return QObject::tr("Stage");
    case T::PodSet: return QObject::tr("Pods");
    case T::BoosterSet: return QObject::tr("Boosters");
    default: return QObject::tr(typeLabel(t));
    }
}

// A new body part takes the radius of its neighbour so the profile stays continuous, as a
// builder would pick a tube that fits (OpenRocket's automatic radius does the same).
void fitToNeighbour(Component& c, const Component& parent, int row)
{
    const Component* prev = nullptr;
    for (int i = row - 1; i >= 0 && !prev; --i)
        if (parent.child(static_cast<size_t>(i))->isBodyComponent())
            prev = parent.child(static_cast<size_t>(i));
    if (!prev)
        return;
    const double r = prev->outerRadiusAt(prev->length());
    if (!(r > 0))
        return;
    try {
        if (c.type() == T::BodyTube)
            c.mutableProps().set(BodyTube::OuterRadius, r);
        else if (c.type() == T::Transition)
            c.mutableProps().set(Transition::ForeRadius, r);
    } catch (const InputError&) {
        // Out of the new part's range: keep its defaults.
    }
}
// The radius a new stage's tube takes: the aft end of the stage fore of it, or for a new
// uppermost stage the fore end of the stage that follows, so the body stays continuous.
double stageJoinRadius(const Component& rocket, int row)
{
    auto bodyParts = [](const Component& stage) {
        std::vector<const Component*> out;
        for (size_t i = 0; i < stage.childCount(); ++i)
            if (stage.child(i)->isBodyComponent())
                out.push_back(stage.child(i));
        return out;
    };
    if (row > 0 && static_cast<size_t>(row - 1) < rocket.childCount()) {
        const auto parts = bodyParts(*rocket.child(static_cast<size_t>(row - 1)));
        if (!parts.empty())
            return parts.back()->outerRadiusAt(parts.back()->length());
    }
    if (static_cast<size_t>(row) < rocket.childCount()) {
        const auto parts = bodyParts(*rocket.child(static_cast<size_t>(row)));
        if (!parts.empty())
            return parts.front()->outerRadiusAt(0);
    }
    return 0;
}

// A new stage as a builder starts one: named by its number, holding one body tube of the
// neighbouring stage's radius (a stage without a body cannot fly), every rule at its default
// (separation at its motor's ejection, ignition automatic: OpenRocket's defaults).
std::unique_ptr<Component> newStage(const Component& rocket, int row)
{
    auto stage = createComponent(T::Stage);
    stage->setName(QObject::tr("Stage %1").arg(rocket.childCount() + 1).toStdString());
    auto tube = createComponent(T::BodyTube);
    tube->setName(typeLabel(T::BodyTube));
    const double r = stageJoinRadius(rocket, row);
    if (r > 0) {
        try {
            tube->mutableProps().set(BodyTube::OuterRadius, r);
        } catch (const InputError&) {
            // Out of the tube's range: keep its default.
        }
    }
    stage->addChild(std::move(tube));
    return stage;
}

// A new pod or booster set comes with one instance's body (a nose cone on a tube), sized from
// the tube it is added to and placed against it, so that it shows at once and can be edited.
void fillNewInstanceSet(Component& set, const Component& parent)
{
    const double R = parent.outerRadiusAt(0.5 * parent.length());
    if (!(R > 0) || !(parent.length() > 0))
        return;
    const double r = 0.4 * R;
    try {
        auto nose = createComponent(T::NoseCone);
        nose->mutableProps().set("length", 3 * r);
        nose->mutableProps().set("base_radius", r);
        nose->mutableProps().set("shoulder_radius", 0.9 * r);
        auto tube = createComponent(T::BodyTube);
        tube->mutableProps().set(BodyTube::Length, 0.4 * parent.length());
        tube->mutableProps().set(BodyTube::OuterRadius, r);
        tube->mutableProps().set(BodyTube::Thickness, std::min(0.001, 0.1 * r));
        set.mutableProps().set(PodSet::RadialDistanceP, R + r);
        set.addChild(std::move(nose));
        set.addChild(std::move(tube));
    } catch (const InputError&) {
        // A tube too small or too large for the defaults' ranges: leave the set empty.
    }
}
} // namespace

ComponentActions::ComponentActions(DesignDocument* doc, QObject* parent) : QObject(parent), doc_(doc)
{
    for (ComponentType t : typesInOrder()) {
        auto* a = new QAction(componentIcon(t), tr(typeLabel(t)), this);
        a->setIconText(shortLabel(t));
        a->setToolTip(tr("Add a %1").arg(QString(typeLabel(t)).toLower()));
        connect(a, &QAction::triggered, this, [this, t] { addComponent(t); });
        add_.push_back(a);
    }
    delete_ = new QAction(tr("&Delete"), this);
    delete_->setShortcut(QKeySequence::Delete);
    delete_->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    duplicate_ = new QAction(tr("D&uplicate"), this);
    duplicate_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_D));
    moveUp_ = new QAction(tr("Move &up"), this);
    moveUp_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Up));
    moveDown_ = new QAction(tr("Move do&wn"), this);
    moveDown_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Down));
    connect(delete_, &QAction::triggered, this, &ComponentActions::removeSelected);
    connect(duplicate_, &QAction::triggered, this, &ComponentActions::duplicateSelected);
    connect(moveUp_, &QAction::triggered, this, [this] { moveSelected(-1); });
    connect(moveDown_, &QAction::triggered, this, [this] { moveSelected(+1); });
    connect(doc, &DesignDocument::changed, this, [this](unsigned f) {
        if (f & (ChangeTree | ChangeDocument))
            updateEnabled();
    });
    connect(doc, &DesignDocument::aboutToReset, this, [this] { selected_ = nullptr; });
    // A removed part may be freed later by its command: forget it now, never hold it.
    connect(doc, &DesignDocument::componentAboutToBeRemoved, this, [this](Component* parent, int row) {
        const Component* removed = parent->child(static_cast<size_t>(row));
        for (const Component* c = selected_; c; c = c->parent())
            if (c == removed) {
                selected_ = nullptr;
                break;
            }
    });
    updateEnabled();
}

const std::vector<ComponentType>& ComponentActions::addableTypes() const
{
    return typesInOrder();
}

QAction* ComponentActions::addAction(ComponentType t) const
{
    const auto& types = typesInOrder();
    for (size_t i = 0; i < types.size(); ++i)
        if (types[i] == t)
            return add_[i];
    return nullptr;
}

void ComponentActions::setSelection(const Component* c)
{
    selected_ = c;
    updateEnabled();
}

const Component* ComponentActions::insertionStart() const
{
    // With nothing or the rocket itself selected, parts go into the last stage (a Rocket holds
    // only stages), as OpenRocket does.
    const Rocket& r = doc_->rocket();
    if (selected_ && selected_ != &r)
        return selected_;
    return r.childCount() ? r.child(r.childCount() - 1) : &r;
}

bool ComponentActions::placementFor(ComponentType t, ComponentPath* parent, int* row) const
{
    const Component* branch = nullptr;
    for (const Component* a = insertionStart(); a; branch = a, a = a->parent()) {
        if (!a->canHaveChild(t))
            continue;
        *parent = pathOf(*a);
        *row = branch ? branch->indexInParent() + 1 : static_cast<int>(a->childCount());
        return true;
    }
    return false;
}

bool ComponentActions::addComponent(ComponentType t)
{
    ComponentPath parent;
    int row = -1;
    if (!placementFor(t, &parent, &row))
        return false;
    std::unique_ptr<Component> c;
    if (t == T::Stage) {
        c = newStage(doc_->rocket(), row);
    } else {
        c = createComponent(t);
        c->setName(typeLabel(t));
        if (const Component* p = doc_->component(parent)) {
            fitToNeighbour(*c, *p, row);
            if (isInstanceSet(t))
                fillNewInstanceSet(*c, *p);
        }
    }
    auto* cmd = new AddComponentCommand(doc_, parent, row, std::move(c));
    const ComponentPath placed = cmd->insertedPath();
    doc_->undoStack()->push(cmd);
    emit componentPlaced(placed);
    return true;
}

void ComponentActions::removeSelected()
{
    if (!selected_ || !selected_->parent() || !delete_->isEnabled())
        return;
    const ComponentPath p = pathOf(*selected_);
    const ComponentPath parent = p.mid(0, p.size() - 1);
    selected_ = nullptr;
    doc_->undoStack()->push(new RemoveComponentCommand(doc_, p));
    emit componentPlaced(parent);
}

void ComponentActions::duplicateSelected()
{
    if (!selected_ || !selected_->parent())
        return;
    const ComponentPath p = pathOf(*selected_);
    auto* cmd = new AddComponentCommand(doc_, p.mid(0, p.size() - 1), p.last() + 1, selected_->clone(),
                                        tr("Duplicate %1").arg(QString::fromStdString(selected_->name())));
    const ComponentPath placed = cmd->insertedPath();
    doc_->undoStack()->push(cmd);
    emit componentPlaced(placed);
}

void ComponentActions::moveSelected(int delta)
{
    if (!selected_ || !selected_->parent())
        return;
    const ComponentPath p = pathOf(*selected_);
    const ComponentPath parent = p.mid(0, p.size() - 1);
    // Rows are positions before the move: one up is "before the previous", one down is "after
    // the next", i.e. row + 2.
    const int row = delta < 0 ? p.last() - 1 : p.last() + 2;
    if (row < 0 || !MoveComponentCommand::canMove(*doc_, p, parent, row))
        return;
    auto* cmd = new MoveComponentCommand(doc_, p, parent, row);
    cmd->setText(delta < 0 ? tr("Move %1 up").arg(QString::fromStdString(selected_->name()))
                           : tr("Move %1 down").arg(QString::fromStdString(selected_->name())));
    const ComponentPath placed = cmd->movedPath();
    doc_->undoStack()->push(cmd);
    emit componentPlaced(placed);
}

void ComponentActions::updateEnabled()
{
    const auto& types = typesInOrder();
    for (size_t i = 0; i < types.size(); ++i) {
        ComponentPath parent;
        int row = 0;
        add_[i]->setEnabled(placementFor(types[i], &parent, &row));
    }
    const bool part = selected_ && selected_->parent();
    // A rocket keeps at least one stage (its body).
    const bool onlyStage = part && selected_->type() == T::Stage && selected_->parent()->childCount() == 1;
    delete_->setEnabled(part && !onlyStage);
    duplicate_->setEnabled(part);
    const int idx = part ? selected_->indexInParent() : -1;
    moveUp_->setEnabled(part && idx > 0);
    moveDown_->setEnabled(part && static_cast<size_t>(idx + 1) < selected_->parent()->childCount());
}

void ComponentActions::populateAddMenu(QMenu* menu) const
{
    const auto& types = typesInOrder();
    for (size_t i = 0; i < types.size(); ++i) {
        const T t = types[i];
        if (t == T::TrapezoidalFinSet || t == T::InnerTube || t == T::Parachute || t == T::PodSet)
            menu->addSeparator();
        menu->addAction(add_[i]);
    }
}

void ComponentActions::populateEditMenu(QMenu* menu) const
{
    menu->addAction(duplicate_);
    menu->addAction(delete_);
    menu->addSeparator();
    menu->addAction(moveUp_);
    menu->addAction(moveDown_);
}

void ComponentActions::addParallelButton(QToolBar* bar) const
{
    QAction* pods = addAction(T::PodSet);
    QAction* boosters = addAction(T::BoosterSet);
    auto* button = new QToolButton(bar);
    button->setObjectName("addParallel");
    button->setIcon(componentIcon(T::PodSet));
    button->setText(tr("Parallel"));
    button->setToolTip(tr("Add a pod set or a booster set"));
    button->setPopupMode(QToolButton::InstantPopup);
    button->setToolButtonStyle(bar->toolButtonStyle());
    button->setIconSize(bar->iconSize());
    connect(bar, &QToolBar::toolButtonStyleChanged, button, &QToolButton::setToolButtonStyle);
    connect(bar, &QToolBar::iconSizeChanged, button, &QToolButton::setIconSize);
    auto* menu = new QMenu(button);
    menu->addAction(pods);
    menu->addAction(boosters);
    button->setMenu(menu);
    auto follow = [button, pods, boosters] { button->setEnabled(pods->isEnabled() || boosters->isEnabled()); };
    connect(pods, &QAction::changed, button, follow);
    connect(boosters, &QAction::changed, button, follow);
    follow();
    bar->addWidget(button);
}

void ComponentActions::populateToolBar(QToolBar* bar) const
{
    const auto& types = typesInOrder();
    for (size_t i = 0; i < types.size(); ++i) {
        const T t = types[i];
        // In the menus only: the toolbar keeps the parts used in most designs and the stage, and
        // must fit a 1024-pixel window (test_window_editing). Pod and booster sets share one
        // button whose menu offers both.
        if (t == T::Bulkhead || t == T::Streamer || t == T::BoosterSet)
            continue;
        if (t == T::TrapezoidalFinSet || t == T::InnerTube || t == T::Parachute || t == T::PodSet)
            bar->addSeparator();
        if (t == T::PodSet) {
            addParallelButton(bar);
            continue;
        }
        bar->addAction(add_[i]);
    }
}

} // namespace loft::ui
