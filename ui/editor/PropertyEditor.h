#pragma once
// A form generated from a PropertySet's specs (one mechanism for every part and for the
// launch conditions, options and dispersions; no per-field code):
//   Length/Mass/... -> QuantityField in the display unit, range-checked as you type;
//   Choice -> combo box; Flag -> check box; Count -> spin box (a text field if the range
//   exceeds an int, e.g. seeds); optionally a sigma field beside each continuous value.
// A spec "X" that has a flag "override_X" is enabled only while the flag is on; a few values that
// only matter for one choice of another (the constant C_D for the constant drag model, the deploy
// altitude for deployment at an altitude, the site temperature and pressure when they are used,
// a part's C_D and the "covers contents" flags while their override is on) are enabled only
// then (kEnabledWhen in the source).
// For a component target the form starts with its name; a fin set's form ends with its
// lift-curve slope table against Mach (LiftSlopeTableEditor; while it has rows the lift_slope
// field is greyed) and a free-form fin set's with its outline points (FinPointsEditor); a stage's
// with its motor (StageMotorEditor; the fields its place in the rocket leaves unused are greyed);
// an inner tube's with the motor it holds of its own, beside its stage's (TubeMotorEditor).
// Every edit pushes a SetPropertyCommand / RenameComponentCommand; the form never writes the
// design. It follows the document: undo, redo and edits elsewhere refresh the shown values.
#include "DesignDocument.h"
#include "PropertyTarget.h"
#include "model/Materials.h"

#include <QWidget>

#include <optional>
#include <vector>

class QComboBox;
class QGridLayout;
class QLabel;
class QLineEdit;

namespace loft::ui {

class FinPointsEditor;
class LiftSlopeTableEditor;
class StageMotorEditor;
class TubeMotorEditor;
class QuantityField;

// A choice's file name as a form shows it: "power_series" -> "Power series".
QString prettyChoice(const std::string& s);

class PropertyEditor : public QWidget {
    Q_OBJECT
public:
    explicit PropertyEditor(DesignDocument* doc, QWidget* parent = nullptr);

    void setTarget(const PropertyTarget& target);
    void clearTarget();
    std::optional<PropertyTarget> target() const { return target_; }
    // Shows a sigma (Monte Carlo standard deviation) field beside each continuous value.
    void setShowSigma(bool show);
    // Shows only these keys (empty: all), in spec order.
    void setKeys(const std::vector<std::string>& keys);

    // The editor widget of a key (QuantityField, QComboBox, QCheckBox, QSpinBox), for tests and
    // for focusing; nullptr if not shown.
    QWidget* editorFor(const std::string& key) const;
    QuantityField* sigmaFieldFor(const std::string& key) const;
    QLineEdit* nameEdit() const { return nameEdit_; }
    // The material choice above a density property of a part ("density": the part's material;
    // "line_density": a parachute's shroud lines'); nullptr when not shown.
    QComboBox* materialCombo(const std::string& densityKey = "density") const;
    // The points table of a free-form fin set target; nullptr otherwise.
    FinPointsEditor* finPointsEditor() const { return finPoints_; }
    // The lift-slope table of a fin set target; nullptr otherwise.
    LiftSlopeTableEditor* liftSlopeTableEditor() const { return liftSlopes_; }
    // A stage's motor and role below its fields; nullptr for other targets.
    StageMotorEditor* stageMotorEditor() const { return stageMotor_; }
    // An inner tube's own motor (beside its stage's) below its fields; nullptr for other targets.
    TubeMotorEditor* tubeMotorEditor() const { return tubeMotor_; }

private:
    struct Row {
        int index;
        QWidget* editor = nullptr;
        QuantityField* sigma = nullptr;
        QLabel* error = nullptr;
        int enabledBy = -1;     // index of the controlling property, or -1
        double enabledValue = 1;  // the value it must have
    };
    void rebuild();
    void refreshValues();
    const Row* rowFor(const std::string& key) const;  // nullptr if the key has no row
    void addRow(int index, int gridRow);
    // The materials combo above a part's density property (model/Materials.h): listed materials
    // of the property's kind and "Custom".
    struct MaterialRow {
        int index;  // the density property
        MaterialKind kind;
        QComboBox* combo;
    };
    void addMaterialRow(int densityIndex, MaterialKind kind, int gridRow);
    void refreshMaterials();
    void push(int index, bool sigma, double value);
    const PropertySet* set() const;

    DesignDocument* doc_;
    std::optional<PropertyTarget> target_;
    const std::vector<PropertySpec>* builtFor_ = nullptr;
    bool showSigma_ = false;
    std::vector<std::string> keys_;
    QGridLayout* grid_;
    QWidget* body_ = nullptr;
    QLineEdit* nameEdit_ = nullptr;
    QLabel* typeLabel_ = nullptr;
    FinPointsEditor* finPoints_ = nullptr;
    LiftSlopeTableEditor* liftSlopes_ = nullptr;
    StageMotorEditor* stageMotor_ = nullptr;
    TubeMotorEditor* tubeMotor_ = nullptr;
    std::vector<MaterialRow> materials_;
    std::vector<Row> rows_;
};

} // namespace loft::ui
