#pragma once
// The banner across the top of the Flight page while the design holds anything that is not
// simulated as designed: every warning of its file and of setting up and flying its current
// state (WarningsList, which it holds), under a headline naming what is affected ("Not simulated
// as designed: Pod set, motor"). A flight that does not complete (it tumbles, it has no motor) is
// the design simulated as designed: with nothing else to say the headline says the flight does
// not complete. Hidden while there is nothing to say, so a flight shown without it is the design
// as drawn.
#include "widgets/WarningsList.h"

#include <QFrame>

class QLabel;

namespace loft::ui {

class WarningBanner : public QFrame {
    Q_OBJECT
public:
    WarningBanner(DesignDocument* doc, LiveFlight* live, QWidget* parent = nullptr);

    WarningsList* list() const { return list_; }
    QLabel* headline() const { return headline_; }

private:
    void refresh();

    WarningsList* list_;
    QLabel* headline_;
};

} // namespace loft::ui
