#include "editor/TubeMotorEditor.h"

#include "commands/SetTubeMotorCommand.h"
#include "editor/PropertyEditor.h"
#include "model/InnerParts.h"
#include "motors/TubeMotors.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

namespace loft::ui {

namespace {
// The stage's field spec a tube's own motor takes its choices and range from (the .loft writes
// the tube's motor numbers under the stage's names: docs/design-format.md).
const PropertySpec& stageSpec(const Stage& stage, int index)
{
    return stage.props().specs()[static_cast<size_t>(index)];
}
} // namespace

TubeMotorEditor::TubeMotorEditor(DesignDocument* doc, const ComponentPath& tube, QWidget* parent)
    : QWidget(parent), doc_(doc), tube_(tube)
{
    auto* l = new QVBoxLayout(this);
    l->setContentsMargins(0, 6, 0, 0);
    motor_ = new QLabel(this);
    motor_->setWordWrap(true);
    motor_->setObjectName(QStringLiteral("tubeMotor"));
    choose_ = new QPushButton(tr("Choose motor\u2026"), this);
    choose_->setToolTip(tr("The motor library, filtered to this tube's bore: a motor of the tube's own, "
                           "beside its stage's"));
    remove_ = new QPushButton(tr("Remove motor"), this);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(choose_);
    buttons->addWidget(remove_);
    buttons->addStretch(1);

    ignition_ = new QComboBox(this);
    ignition_->setToolTip(tr("What lights this motor (as a stage's ignition: automatic is launch in the aft-most "
                             "stage, the ejection charge of the stage below above it)"));
    ignitionDelay_ = new QDoubleSpinBox(this);
    ignitionDelay_->setDecimals(1);
    ignitionDelay_->setSuffix(tr(" s"));
    ignitionDelay_->setToolTip(tr("Counted from the ignition event"));
    ejectionDelay_ = new QDoubleSpinBox(this);
    ejectionDelay_->setDecimals(1);
    ejectionDelay_->setSuffix(tr(" s"));
    ejectionDelay_->setToolTip(tr("Burnout to ejection charge (it lights and separates nothing: the stage's own "
                                  "motor's events stay the stage's)"));
    plugged_ = new QCheckBox(tr("Plugged"), this);
    plugged_->setToolTip(tr("No ejection charge"));
    if (const Stage* stage = stageOf(doc->component(tube))) {
        for (const std::string& choice : stageSpec(*stage, Stage::IgnitionEventP).choices)
            ignition_->addItem(prettyChoice(choice));
        const PropertySpec& ign = stageSpec(*stage, Stage::IgnitionDelayP);
        ignitionDelay_->setRange(ign.min, ign.max);
        const PropertySpec& ej = stageSpec(*stage, Stage::MotorDelayP);
        ejectionDelay_->setRange(ej.min, ej.max);
    }
    auto* numbers = new QGridLayout;
    numbers->addWidget(new QLabel(tr("Ignition"), this), 0, 0);
    numbers->addWidget(ignition_, 0, 1);
    numbers->addWidget(new QLabel(tr("after"), this), 0, 2);
    numbers->addWidget(ignitionDelay_, 0, 3);
    numbers->addWidget(new QLabel(tr("Ejection delay"), this), 1, 0);
    numbers->addWidget(ejectionDelay_, 1, 1);
    numbers->addWidget(plugged_, 1, 3);
    numbers->setColumnStretch(4, 1);
    l->addWidget(motor_);
    l->addLayout(buttons);
    l->addLayout(numbers);

    connect(choose_, &QPushButton::clicked, this, &TubeMotorEditor::choose);
    connect(remove_, &QPushButton::clicked, this, &TubeMotorEditor::removeMotor);
    connect(ignition_, QOverload<int>::of(&QComboBox::activated), this,
            [this](int e) { setIgnition(e, ignitionDelay_->value()); });
    connect(ignitionDelay_, &QDoubleSpinBox::editingFinished, this,
            [this] { setIgnition(ignition_->currentIndex(), ignitionDelay_->value()); });
    connect(ejectionDelay_, &QDoubleSpinBox::editingFinished, this,
            [this] { setEjectionDelay(ejectionDelay_->value()); });
    connect(plugged_, &QCheckBox::toggled, this, [this](bool on) { setPlugged(on); });
    connect(doc, &DesignDocument::changed, this, &TubeMotorEditor::refresh);
    refresh();
}

void TubeMotorEditor::refresh()
{
    const auto* tube = dynamic_cast<const InnerTube*>(doc_->component(tube_));
    if (!tube)
        return;
    const QString why = whyNoOwnMotor(*tube);
    const loft::MountMotor& m = tube->motor;
    QString text;
    if (!m.empty()) {
        const int copies = static_cast<int>(tube->clusterOffsets().size());
        const QString what = copies > 1 ? tr("%1 \u00d7 %2").arg(copies).arg(mountMotorText(m)) : mountMotorText(m);
        const QString ejection = m.plugged ? tr("plugged") : tr("ejection %1 s after burnout").arg(m.ejectionDelay_s);
        text = tr("<b>Motor</b>: %1 (%2), %3").arg(what.toHtmlEscaped(), ignitionText(m, inAftMostStage(*tube)), ejection);
        if (!why.isEmpty())
            text += QStringLiteral("<br>") + tr("It does not fly: %1").arg(why.toHtmlEscaped());
        else
            text += QStringLiteral("<br>") + tr("A motor of the tube's own, beside its stage's; it lights and separates "
                                                "nothing (other motors per configuration: Motor configurations).");
    } else {
        text = why.isEmpty() ? tr("<b>No motor of its own</b>: choose one to fly a motor in this tube beside its stage's.")
                             : tr("<b>No motor of its own</b>: %1").arg(why.toHtmlEscaped());
    }
    motor_->setText(text);
    choose_->setEnabled(why.isEmpty());
    remove_->setEnabled(!m.empty());  // also a motor the contract refuses, so that it can go
    const bool numbers = why.isEmpty() && !m.empty();
    const QSignalBlocker b1(ignition_), b2(ignitionDelay_), b3(ejectionDelay_), b4(plugged_);
    ignition_->setCurrentIndex(static_cast<int>(m.ignitionEvent));
    ignitionDelay_->setValue(m.ignitionDelay_s);
    ejectionDelay_->setValue(m.ejectionDelay_s);
    plugged_->setChecked(m.plugged);
    for (QWidget* w : {static_cast<QWidget*>(ignition_), static_cast<QWidget*>(ignitionDelay_),
                       static_cast<QWidget*>(plugged_)})
        w->setEnabled(numbers);
    ejectionDelay_->setEnabled(numbers && !m.plugged);
}

bool TubeMotorEditor::change(const QString& text, const std::function<void(loft::MountMotor&)>& edit, bool needsMotor)
{
    const auto* tube = dynamic_cast<const InnerTube*>(doc_->component(tube_));
    if (!tube || !whyNoOwnMotor(*tube).isEmpty() || (needsMotor && tube->motor.empty()))
        return false;
    loft::MountMotor m = tube->motor;
    edit(m);
    const loft::MountMotor& now = tube->motor;
    if (m.motorRef == now.motorRef && m.motor == now.motor && m.ejectionDelay_s == now.ejectionDelay_s
        && m.plugged == now.plugged && m.ignitionEvent == now.ignitionEvent && m.ignitionDelay_s == now.ignitionDelay_s)
        return false;
    doc_->undoStack()->push(new SetTubeMotorCommand(doc_, tube_, std::move(m), text.arg(QString::fromStdString(tube->name()))));
    return true;
}

bool TubeMotorEditor::assign(const MotorBrowser::Choice& choice)
{
    if (choice.motorRef.empty())
        return false;
    return change(tr("Motor %1 in %2").arg(QString::fromStdString(choice.motorRef)),
                  [&](loft::MountMotor& m) { m = withChosenMotor(m, choice.motorRef, choice.delay_s, choice.plugged); },
                  false);
}

bool TubeMotorEditor::removeMotor()
{
    const auto* tube = dynamic_cast<const InnerTube*>(doc_->component(tube_));
    if (!tube || tube->motor.empty())
        return false;
    doc_->undoStack()->push(new SetTubeMotorCommand(doc_, tube_, loft::MountMotor{},
                                                    tr("Remove the motor of %1").arg(QString::fromStdString(tube->name()))));
    return true;
}

bool TubeMotorEditor::setIgnition(int ignitionEvent, double delay_s)
{
    const Stage* stage = stageOf(doc_->component(tube_));
    if (!stage || !stage->props().validate(Stage::IgnitionEventP, ignitionEvent).empty()
        || !stage->props().validate(Stage::IgnitionDelayP, delay_s).empty())
        return false;
    return change(tr("Ignition of the motor in %1"), [&](loft::MountMotor& m) {
        m.ignitionEvent = static_cast<IgnitionEvent>(ignitionEvent);
        m.ignitionDelay_s = delay_s;
    });
}

bool TubeMotorEditor::setEjectionDelay(double delay_s)
{
    const Stage* stage = stageOf(doc_->component(tube_));
    if (!stage || !stage->props().validate(Stage::MotorDelayP, delay_s).empty())
        return false;
    return change(tr("Ejection delay of the motor in %1"), [&](loft::MountMotor& m) { m.ejectionDelay_s = delay_s; });
}

bool TubeMotorEditor::setPlugged(bool plugged)
{
    return change(tr("Plugging of the motor in %1"), [&](loft::MountMotor& m) { m.plugged = plugged; });
}

void TubeMotorEditor::choose()
{
    const auto* tube = dynamic_cast<const InnerTube*>(doc_->component(tube_));
    if (!tube || !whyNoOwnMotor(*tube).isEmpty())
        return;
    MotorBrowser browser(doc_, nullptr, this, tube_);
    browser.setChooseOnly();
    if (browser.exec() == QDialog::Accepted && browser.chosen())
        assign(*browser.chosen());
}

} // namespace loft::ui
