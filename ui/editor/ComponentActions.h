#pragma once
// The editing actions of the component tree, shared by the toolbar, the Edit menu and the
// tree's context menu: "Add <type>" for every part type (enabled only where the selected part,
// or one of its ancestors, may hold that type), Delete, Duplicate, Move up, Move down.
// "Add stage" inserts a stage holding one body tube of its neighbour's radius (one step); the only
// stage cannot be deleted. Each action pushes one undo command; after an add/duplicate/move, componentPlaced() names the
// part so the view can select it.
#include "DesignDocument.h"

#include <QAction>
#include <QObject>

#include <vector>

class QMenu;
class QToolBar;

namespace loft::ui {

class ComponentActions : public QObject {
    Q_OBJECT
public:
    explicit ComponentActions(DesignDocument* doc, QObject* parent = nullptr);

    // The part the actions act on (nullptr: nothing selected; adds then go to the last stage).
    void setSelection(const Component* c);
    const Component* selection() const { return selected_; }

    // Where a new part of type `t` goes for the current selection: the selection itself when it
    // can hold the type (appended), else behind the selection's branch in the nearest ancestor
    // that can. False when no place exists.
    bool placementFor(ComponentType t, ComponentPath* parent, int* row) const;

    QAction* addAction(ComponentType t) const;
    const std::vector<ComponentType>& addableTypes() const;
    QAction* deleteAction() const { return delete_; }
    QAction* duplicateAction() const { return duplicate_; }
    QAction* moveUpAction() const { return moveUp_; }
    QAction* moveDownAction() const { return moveDown_; }

    // Add submenu grouped as OpenRocket does (body, fins and outside, inside, recovery).
    void populateAddMenu(QMenu* menu) const;
    void populateEditMenu(QMenu* menu) const;  // delete, duplicate, move up/down
    // The toolbar offers pod and booster sets behind one button, "Parallel" (object name
    // "addParallel"), whose menu holds both add actions (the toolbar fits a 1024-pixel window);
    // it is enabled while either is.
    void populateToolBar(QToolBar* bar) const;

    // Adds a new part of type `t` (what the add actions do); returns false if there is no place.
    bool addComponent(ComponentType t);

signals:
    void componentPlaced(const loft::ui::ComponentPath& path);

private:
    void updateEnabled();
    void addParallelButton(QToolBar* bar) const;
    void removeSelected();
    void duplicateSelected();
    void moveSelected(int delta);
    const Component* insertionStart() const;

    DesignDocument* doc_;
    const Component* selected_ = nullptr;
    std::vector<QAction*> add_;  // parallel to addableTypes()
    QAction* delete_;
    QAction* duplicate_;
    QAction* moveUp_;
    QAction* moveDown_;
};

} // namespace loft::ui
