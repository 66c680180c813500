#pragma once
// Sets Design::motorRef (a thrust-curve file path, "path#DESIGNATION", or a library id) and,
// with the second constructor, the design's own motor numbers (Design::motorSettings).
#include "../DesignDocument.h"

#include <QUndoCommand>

namespace loft::ui {

class SetMotorCommand : public QUndoCommand {
public:
    SetMotorCommand(DesignDocument* doc, const std::string& motorRef, QUndoCommand* parent = nullptr);
    SetMotorCommand(DesignDocument* doc, const std::string& motorRef, const MotorSettings& settings,
                    QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    DesignDocument* doc_;
    std::string old_, new_;
    MotorSettings oldSettings_, newSettings_;
    bool withSettings_ = false;
};

} // namespace loft::ui
