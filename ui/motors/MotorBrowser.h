#pragma once
// Motor -> Choose from library: the bundled ThrustCurve.org library in a sortable table with a
// search field and filters by diameter, impulse class and manufacturer; the selected motor's
// thrust curve and summary; "Use motor" assigns it (library id) to the chosen mount, with the
// ejection delay picked from the motor's listed delays.
// By default only motors made for the chosen mount's bore are listed ("Fits the mount", off:
// every diameter); the design's current motor is preselected; a motor wider or longer than the
// mount is flagged under the preview; the Source column tells two curves of one motor apart.
// Every stage's mount is listed: the motor goes to the chosen mount's stage (MotorAssignment.h),
// and the delays offered start from that mount's motor; an inner tube that holds a motor of its
// own beside its stage's (motors/TubeMotors.h) gets the chosen one in its place instead (one
// SetTubeMotorCommand; the tube does not become the stage's mount).
#include "DesignDocument.h"
#include "motor/MotorLibrary.h"

#include <QDialog>

#include <optional>
#include <string>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableView;

namespace loft {
class InnerTube;
}

namespace loft::ui {

class MotorFilterProxy;
class MotorPreview;
class MotorTableModel;

class MotorBrowser : public QDialog {
    Q_OBJECT
public:
    // `library` defaults to the bundled one; it must outlive the dialog. `mount` preselects a
    // mount (a stage's, from its form); default: the design's motor's.
    explicit MotorBrowser(DesignDocument* doc, const MotorLibrary* library = nullptr, QWidget* parent = nullptr,
                          const ComponentPath& mount = {});

    QLineEdit* searchField() const { return search_; }
    QComboBox* diameterFilter() const { return diameter_; }
    QComboBox* classFilter() const { return class_; }
    QComboBox* manufacturerFilter() const { return maker_; }
    QCheckBox* fitsMountFilter() const { return fitsMount_; }
    QComboBox* mountChoice() const { return mount_; }

    // The selected motor's listed delays (s), "Plugged (no ejection charge)" and "Keep the
    // design's delay"; item data: the delay in s, -1 to keep, -2 for plugged.
    QComboBox* delayChoice() const { return delay_; }
    // Why the selected motor does not fit the chosen mount; empty if it fits.
    QString fitWarning() const;
    int visibleCount() const;
    void selectRow(int proxyRow);
    const Motor* selectedMotor() const;

    // Choosing only (the motor configurations editor, MotorConfigurationsDialog): "Use motor"
    // closes the dialog with the choice in chosen() and assigns nothing; the mount is fixed. For
    // an inner tube's own motor (beside its stage's, motors/TubeMotors.h) the list is filtered to
    // the tube's bore and the delay kept is that motor's.
    struct Choice {
        std::string motorRef;
        std::optional<double> delay_s;  // unset: keep the delay
        std::optional<bool> plugged;    // unset: keep it
    };
    void setChooseOnly();
    const std::optional<Choice>& chosen() const { return chosen_; }

    void accept() override;

private:
    // The chosen mount when the motor goes to an inner tube's own motor (motors/TubeMotors.h):
    // choosing only for such a tube, or using a motor on a tube that already holds its own (it
    // is replaced there; the tube does not become its stage's mount). Null otherwise.
    const InnerTube* ownMotorTubeChosen() const;
    void showSelected();
    void applyMountFilter();

    DesignDocument* doc_;
    const MotorLibrary* library_;
    MotorTableModel* model_;
    MotorFilterProxy* proxy_;
    QLineEdit* search_;
    QComboBox* diameter_;
    QComboBox* class_;
    QComboBox* maker_;
    QTableView* table_;
    MotorPreview* preview_;
    QComboBox* mount_;
    QCheckBox* fitsMount_;
    QComboBox* delay_;
    QLabel* fit_;
    QPushButton* use_;
    bool chooseOnly_ = false;
    std::optional<Choice> chosen_;
};

} // namespace loft::ui
