#pragma once
// Sets the motor an inner tube holds of its own (InnerTube::motor, beside its stage's mount:
// model/InnerParts.h), whole: reference, numbers, exact curve, ejection delay, plugging and
// ignition rule; an empty one removes it. Undo restores the motor the tube held (an OpenRocket
// import's exact curve included). The tube's per-configuration entries are the motor
// configurations' (SetConfigurationsCommand).
#include "../DesignDocument.h"

#include <QUndoCommand>

namespace loft::ui {

class SetTubeMotorCommand : public QUndoCommand {
public:
    SetTubeMotorCommand(DesignDocument* doc, const ComponentPath& tube, loft::MountMotor motor, const QString& text,
                        QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    DesignDocument* doc_;
    ComponentPath tube_;
    loft::MountMotor old_, new_;
};

} // namespace loft::ui
