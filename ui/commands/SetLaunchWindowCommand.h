#pragma once
// Sets the Monte Carlo launch window (UTC, unix seconds: each run's launch instant is drawn
// uniformly from [start, end], LaunchConditions::launchWindowStart_s/End_s; both NaN clears it)
// as one undo step. The caller checks the window (both ends, start not after end).
#include "../DesignDocument.h"

#include <QUndoCommand>

namespace loft::ui {

class SetLaunchWindowCommand : public QUndoCommand {
public:
    SetLaunchWindowCommand(DesignDocument* doc, double start_s, double end_s, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    DesignDocument* doc_;
    double oldStart_, oldEnd_, newStart_, newEnd_;
};

} // namespace loft::ui
