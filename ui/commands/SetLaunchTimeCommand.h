#pragma once
// Sets the launch instant (UTC, unix seconds; NaN clears it) as one undo step.
#include "../DesignDocument.h"

#include <QUndoCommand>

namespace loft::ui {

class SetLaunchTimeCommand : public QUndoCommand {
public:
    SetLaunchTimeCommand(DesignDocument* doc, double unixTime_s, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    DesignDocument* doc_;
    double old_, new_;
};

} // namespace loft::ui
