// The profile per motor configuration and the pods from aft (issue 11 section 3: "the profile
// draws every stage, booster and pod"):
//  - with a named configuration shown (the stability panel's choice), the stages it switches off
//    are the view's switchedOffStages and are drawn washed out (lighter than as built; the nose,
//    which flies, unchanged), and the CG mark of the rocket it flies sits where that rocket sits
//    in the rocket as built: a configuration that switches off the sustainer flies the booster
//    alone, whose own positions start at its fore end, so its CG is drawn the sustainer's length
//    (the sum of its body parts, Stage::length) further aft;
//  - the view from aft draws every pod and booster instance of OpenRocket's pod examples at the
//    set's radial distance and angle (PodSet::radialDistance_m, instanceAngle_rad, read from the
//    tree, not from the geometry the view draws): the pod's body colour at each instance's axis;
//  - the side view draws each instance where it is seen from the side: three pods at 0, 120 and
//    240 degrees from the top show one above the body at the radial distance d and two below
//    at d cos 120 = -d / 2 (none at -d, where a second instance was drawn before); a pod on the
//    near side (the view is from 270 degrees) and its fins are drawn over the body, a fin seen
//    edge-on shows its thickness;
//  - the side view draws the motor of every stage in its mount (the upper stages' own too);
//  - with a middle stage switched off, only what lies aft of it is drawn shifted (asBuiltX_m).
#include "NearCompare.h"
#include "ComponentNamed.h"
#include "DesignDocument.h"
#include "UiTestSupport.h"
#include "commands/SetPropertyCommand.h"
#include "editor/ComponentActions.h"
#include "editor/LiveAnalysis.h"
#include "editor/RocketProfileView.h"
#include "editor/StabilityPanel.h"
#include "model/Assembly.h"
#include "model/BodyTube.h"
#include "model/FinSet.h"
#include "model/InnerParts.h"
#include "model/PodSet.h"
#include "motor/Motor.h"

#include <QComboBox>
#include <QImage>
#include <QPainter>
#include <QtTest>

#include <algorithm>
#include <array>
#include <cmath>

using namespace loft;
using namespace loft::ui;

namespace {

const QSize kSize(1200, 400);

QImage renderOf(const RocketProfileView& view)
{
    QImage img(kSize, QImage::Format_ARGB32);
    QPainter p(&img);
    view.render(p, QRectF(QPointF(), QSizeF(kSize)));
    p.end();
    return img;
}

int brightness(const QImage& img, QPointF at)
{
    const QColor c = img.pixelColor(at.toPoint());
    return c.red() + c.green() + c.blue();
}

bool near(QColor a, QColor b, int tolerance)
{
    return std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) + std::abs(a.blue() - b.blue()) < tolerance;
}

// The bundled two-stage example with "Sustainer only" (booster off) and "Booster only"
// (sustainer off).
void openTwoStageWithConfigurations(DesignDocument& doc)
{
    const QString path = uitest::examplePath("two-stage-hpr.loft");
    doc.open(path);
    Design d(doc.design());
    d.configurations.push_back({"Sustainer only", {"Booster"}});
    d.configurations.push_back({"Booster only", {"Sustainer"}});
    doc.resetDesign(d, path);
}

// A trapezoidal fin set of `count` fins, the first at 90 degrees from the top; `shape`: root
// chord, tip chord, span, sweep.
std::unique_ptr<TrapezoidalFinSet> finSet(const char* name, int count, const std::array<double, 4>& shape,
                                          AxialMethod method, double offset)
{
    auto fins = std::make_unique<TrapezoidalFinSet>();
    fins->setName(name);
    fins->mutableProps().set(FinSet::FinCount, count);
    fins->mutableProps().set(FinSet::Rotation, 0.5 * M_PI);
    const int props[] = {TrapezoidalFinSet::RootChord, TrapezoidalFinSet::TipChord, TrapezoidalFinSet::Span,
                         TrapezoidalFinSet::Sweep};
    for (size_t i = 0; i < shape.size(); ++i)
        fins->mutableProps().set(props[i], shape[i]);
    fins->mutableProps().set(Component::AxialMethodP, static_cast<double>(method));
    fins->mutableProps().set(Component::AxialOffset, offset);
    return fins;
}

void choose(QComboBox* box, const QString& name)
{
    const int item = box->findData(name);
    QVERIFY(item >= 0);
    box->setCurrentIndex(item);
    emit box->activated(item);
}

} // namespace

class TestProfileConfigurations : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { uitest::isolateSettings(); }

    void switchedOffStagesAreGreyedAndTheMarksFollow()
    {
        DesignDocument doc;
        openTwoStageWithConfigurations(doc);
        LiveAnalysis live(&doc);
        StabilityPanel panel(&live);
        RocketProfileView view(&live);
        view.resize(kSize);
        const Component& sustainer = *doc.rocket().child(0);
        const Component& booster = *doc.rocket().child(1);
        QCOMPARE(QString::fromStdString(booster.name()), QString("Booster"));

        // As built: nothing greyed, the marks from the nose.
        QVERIFY(view.switchedOffStages().empty());
        QCOMPARE(view.shownRocketOffset_m(), 0.0);
        const QImage built = renderOf(view);
        const auto lay = view.layout(QRectF(QPointF(), QSizeF(kSize)));
        QVERIFY(lay);
        // Just inside the booster's top edge, halfway along it; and inside the nose cone.
        const double boosterMid = booster.absoluteX() + 0.5 * booster.length();
        const double boosterR = booster.child(0)->outerRadiusAt(0);
        const QPointF inBooster = lay->side.at(boosterMid, boosterR) + QPointF(0, 3);
        const Component& nose = *sustainer.child(0);
        const QPointF inNose = lay->side.at(0.8 * nose.length(), 0.2 * nose.outerRadiusAt(nose.length()));

        choose(panel.namedConfigurationBox(), "Sustainer only");
        QCOMPARE(live.shownConfiguration(), std::string("Sustainer only"));
        QCOMPARE(view.switchedOffStages(), std::vector<ComponentPath>{pathOf(booster)});
        QCOMPARE(view.shownRocketOffset_m(), 0.0);
        const QImage sustainerOnly = renderOf(view);
        QVERIFY2(brightness(sustainerOnly, inBooster) > brightness(built, inBooster) + 15,
                 qPrintable(QString("%1 vs %2").arg(brightness(sustainerOnly, inBooster)).arg(brightness(built, inBooster))));
        QCOMPARE(sustainerOnly.pixelColor(inNose.toPoint()), built.pixelColor(inNose.toPoint()));
        // From aft, the flying sustainer's top fin shows over the booster's (larger, at the
        // same angle) pale one: at its mid-span, the dark of a drawn fin (a fin seen edge-on is
        // a few pixels wide, mostly outline), not the pale one's colours.
        const RocketGeometry& g = live.current().geometry;
        QCOMPARE(int(g.fins.size()), 2);
        const FinGeometry& upper = g.fins.front().xRootLeadingEdge_m < g.fins.back().xRootLeadingEdge_m ? g.fins.front() : g.fins.back();
        const FinGeometry& lower = &upper == &g.fins.front() ? g.fins.back() : g.fins.front();
        QVERIFY(lower.planform.span_m > upper.planform.span_m && lower.rotation_rad == upper.rotation_rad);
        const double midSpan = upper.bodyRadius_m + 0.5 * upper.planform.span_m;
        const QPointF topFin = lay->aftCentre + QPointF(std::sin(upper.rotation_rad), -std::cos(upper.rotation_rad)) * (midSpan * lay->aftScale);
        QVERIFY2(brightness(sustainerOnly, topFin) < 400, qPrintable(sustainerOnly.pixelColor(topFin.toPoint()).name()));

        // The sustainer off: the booster flies alone, its CG drawn from its fore end as built.
        choose(panel.namedConfigurationBox(), "Booster only");
        QCOMPARE(view.switchedOffStages(), std::vector<ComponentPath>{pathOf(sustainer)});
        double sustainerLength = 0;
        for (const auto& part : sustainer.children())
            if (part->isBodyComponent())
                sustainerLength += part->length();
        QVERIFY(sustainerLength > 0.5);
        QVERIFY(std::abs(view.shownRocketOffset_m() - sustainerLength) < 1e-12);
        QVERIFY2(live.current().valid, qPrintable(live.current().error));
        const double cg = live.current().stability.cg_m;  // from the booster's fore end
        QVERIFY(cg > 0 && cg < booster.length());
        const QImage boosterOnly = renderOf(view);
        // The CG mark's filled quarter (upper right of its centre), where the booster's CG is.
        const QColor cgBlue(20, 60, 160);
        const QPointF mark = lay->side.at(sustainerLength + cg, 0) + QPointF(4, -4);
        QVERIFY2(near(boosterOnly.pixelColor(mark.toPoint()), cgBlue, 40),
                 qPrintable(boosterOnly.pixelColor(mark.toPoint()).name()));
        const QPointF unshifted = lay->side.at(cg, 0) + QPointF(4, -4);
        QVERIFY(!near(boosterOnly.pixelColor(unshifted.toPoint()), cgBlue, 40));

        // Back to as built: nothing greyed again.
        choose(panel.namedConfigurationBox(), QString());
        QVERIFY(view.switchedOffStages().empty());
        QCOMPARE(renderOf(view).pixelColor(inBooster.toPoint()), built.pixelColor(inBooster.toPoint()));
    }

    void aMiddleStageSwitchedOffShiftsOnlyWhatLiesAftOfIt()
    {
        // Three stage low power rocket.ork with a configuration that switches off the middle stage: the rocket
        // it flies is the sustainer with the booster right behind it (configuredDesign stacks
        // the flying stages from the nose). A position in the sustainer stays where it is; one
        // in the booster is drawn the middle stage's length further aft (Stage::length), in the
        // booster as built. Before, every position moved by the one offset of the fore-most
        // flying stage (0 here), so the booster's marks sat in the middle stage.
        DesignDocument doc;
        const QString path = QStringLiteral(LOFT_SHARED_DIR "/openrocket/examples/Three stage low power rocket.ork");
        doc.open(path);
        QCOMPARE(int(doc.rocket().childCount()), 3);
        Design d(doc.design());
        d.configurations.push_back({"No middle", {doc.rocket().child(1)->name()}});
        doc.resetDesign(d, path);
        LiveAnalysis live(&doc);
        live.setNamedConfiguration(std::string("No middle"));
        RocketProfileView view(&live);
        view.resize(kSize);
        QCOMPARE(view.switchedOffStages(), std::vector<ComponentPath>{pathOf(*doc.rocket().child(1))});
        QCOMPARE(view.shownRocketOffset_m(), 0.0);
        const double lTop = doc.rocket().child(0)->length(), lMiddle = doc.rocket().child(1)->length();
        QVERIFY(lTop > 0 && lMiddle > 0);
        QCOMPARE(view.asBuiltX_m(0.5 * lTop), 0.5 * lTop);
        const double inBottom = lTop + 0.5 * doc.rocket().child(2)->length();  // in the flown rocket
        LOFT_COMPARE_ABS(view.asBuiltX_m(inBottom), doc.rocket().child(2)->absoluteX() + 0.5 * doc.rocket().child(2)->length(), 1e-12);
        LOFT_COMPARE_ABS(view.asBuiltX_m(inBottom) - inBottom, lMiddle, 1e-12);

        // The booster's motor (the flown rocket's aft-most, the last the analysis lists) is
        // drawn where the as-built view draws it, in the booster's mount; not the middle stage's
        // length further fore, where the one offset put it.
        QVERIFY2(live.current().valid, qPrintable(live.current().error));
        QVERIFY(!live.current().motors.empty());
        const DesignAnalysis::ShownMotor flown = live.current().motors.back();
        const double flownMiddle = flown.foreX_m + 0.5 * flown.length_m;
        QVERIFY(flownMiddle > lTop);
        const auto lay = view.layout(QRectF(QPointF(), QSizeF(kSize)));
        QVERIFY(lay);
        const QImage noMiddle = renderOf(view);
        live.setNamedConfiguration(std::string());  // as built: every stage, positions as built
        QVERIFY(view.switchedOffStages().empty());
        const DesignAnalysis::ShownMotor built = live.current().motors.back();
        QCOMPARE(built.name, flown.name);
        LOFT_COMPARE_ABS(view.asBuiltX_m(built.foreX_m), built.foreX_m, 0.0);
        LOFT_COMPARE_ABS(built.foreX_m - flown.foreX_m, lMiddle, 1e-12);
        const QImage asBuilt = renderOf(view);
        // Off the motor's label, inside its outline, in both renders; the old place shows none.
        const QPoint at = lay->side.at(built.foreX_m + 0.15 * built.length_m, 0.6 * built.radius_m).toPoint();
        const QPoint old = lay->side.at(flown.foreX_m + 0.15 * flown.length_m, 0.6 * flown.radius_m).toPoint();
        QCOMPARE(noMiddle.pixelColor(at), asBuilt.pixelColor(at));
        QVERIFY2(noMiddle.pixelColor(old) != noMiddle.pixelColor(at), qPrintable(noMiddle.pixelColor(old).name()));
    }

    void theSideViewProjectsEachPod()
    {
        DesignDocument doc;
        doc.resetDesign(uitest::finlessRocket(), QString());
        LiveAnalysis live(&doc);
        ComponentActions actions(&doc);
        const Component* tube = doc.rocket().child(0)->child(1);
        actions.setSelection(tube);
        QVERIFY(actions.addComponent(ComponentType::PodSet));
        const auto* pods = static_cast<const PodSet*>(tube->child(0));
        doc.undoStack()->push(new SetPropertyCommand(&doc, PropertyTarget::component(pathOf(*pods)),
                                                     PodSet::InstanceCountP, false, 3.0));
        // Further out, so that the lower two show well below the body.
        doc.undoStack()->push(new SetPropertyCommand(&doc, PropertyTarget::component(pathOf(*pods)),
                                                     PodSet::RadialDistanceP, false, 0.06));
        QCOMPARE(pods->instanceCount(), 3);
        QCOMPARE(pods->angleOffset_rad(), 0.0);
        RocketProfileView view(&live);
        view.resize(kSize);
        const auto lay = view.layout(QRectF(QPointF(), QSizeF(kSize)));
        QVERIFY(lay);
        const QImage img = renderOf(view);
        const double x = pods->absoluteX() + 0.75 * pods->length();  // along the pods' tubes
        const double d = pods->radialDistance_m();
        const double bodyR = tube->outerRadiusAt(0);
        const double podR = pods->child(1)->outerRadiusAt(0);
        QVERIFY(d - podR > bodyR + 0.01);  // the pods stand clear of the body
        const QColor bodyFill(226, 233, 243), paper(252, 252, 253);
        QVERIFY2(near(img.pixelColor(lay->side.at(x, d).toPoint()), bodyFill, 20), "no pod above the body");
        QVERIFY2(near(img.pixelColor(lay->side.at(x, -d).toPoint()), paper, 10), "a pod drawn at -d");
        // The two at +-120 degrees: their lower halves show below the body, down to d / 2 + r.
        const double belowBody = -(bodyR + 0.5 * (0.5 * d + podR - bodyR));
        QVERIFY(0.5 * d + podR > bodyR + 0.005);
        QVERIFY2(near(img.pixelColor(lay->side.at(x, belowBody).toPoint()), bodyFill, 20), "no pod below the body");
    }

    void theSideViewDrawsNearPodsFinsAndEdgeOnFins()
    {
        // The side view is seen from 270 degrees (the aft view's left: the nose on the left). A
        // pod there lies over the body (its axis at d cos 270 = 0), so its fin pointing up (the
        // set's rotation 90 degrees on the instance's 270) shows over the body although it ends
        // inside the body's outline: its root 8 mm, its tip 20 mm above the axis, the body's
        // radius 25 mm. A two-fin set at 90 and 270 degrees is seen edge-on: the near fin shows
        // its 6 mm thickness along its chord across the body.
        Design d = uitest::finlessRocket();
        Component& tube = *d.rocket->child(0)->child(1);
        auto pods = std::make_unique<PodSet>();
        pods->setName("Side pod");
        pods->mutableProps().set(PodSet::InstanceCountP, 1);
        pods->mutableProps().set(PodSet::RadialDistanceP, 0.04);
        pods->mutableProps().set(PodSet::AngleOffsetP, 1.5 * M_PI);
        pods->mutableProps().set(Component::AxialMethodP, static_cast<double>(AxialMethod::Top));
        pods->mutableProps().set(Component::AxialOffset, 0.05);
        auto podTube = std::make_unique<BodyTube>();
        podTube->mutableProps().set(BodyTube::OuterRadius, 0.008);
        podTube->mutableProps().set(BodyTube::Length, 0.15);
        podTube->addChild(finSet("Pod fin", 1, {0.08, 0.04, 0.012, 0.02}, AxialMethod::Top, 0.03));
        pods->addChild(std::move(podTube));
        tube.addChild(std::move(pods));
        auto wings = finSet("Wings", 2, {0.1, 0.05, 0.05, 0.03}, AxialMethod::Bottom, 0.0);
        wings->mutableProps().set(FinSet::Thickness, 0.006);
        tube.addChild(std::move(wings));

        DesignDocument doc;
        doc.resetDesign(d, QString());
        LiveAnalysis live(&doc);
        QVERIFY2(live.current().hasGeometry, qPrintable(live.current().error));
        RocketProfileView view(&live);
        view.resize(kSize);
        const auto lay = view.layout(QRectF(QPointF(), QSizeF(kSize)));
        QVERIFY(lay);
        const QImage img = renderOf(view);
        const QColor bodyFill(226, 233, 243), edgeOn(130, 150, 170);
        const Component& podFinPart = *test::componentNamed(doc.rocket(), "Pod fin");
        const Component& wingPart = *test::componentNamed(doc.rocket(), "Wings");
        QVERIFY(tube.outerRadiusAt(0) > 0.008 + 0.012);  // the pod's fin ends inside the body's outline
        // Halfway up the pod's fin, halfway along its chord there: the fin's colour seen face-on
        // (shade 170: (130, 150, 170)), not the body's.
        const QPointF inPodFin = lay->side.at(podFinPart.absoluteX() + 0.04, 0.008 + 0.006);
        QVERIFY2(near(img.pixelColor(inPodFin.toPoint()), QColor(130, 150, 170), 30),
                 qPrintable(img.pixelColor(inPodFin.toPoint()).name()));
        // The near wing across the body's axis, halfway along its root chord.
        const QPointF inWing = lay->side.at(wingPart.absoluteX() + 0.05, 0);
        QVERIFY2(near(img.pixelColor(inWing.toPoint()), edgeOn, 30), qPrintable(img.pixelColor(inWing.toPoint()).name()));
        // Just off the wing's thickness the body shows again.
        const QPointF offWing = lay->side.at(wingPart.absoluteX() + 0.05, 0.006);
        QVERIFY2(near(img.pixelColor(offWing.toPoint()), bodyFill, 20), qPrintable(img.pixelColor(offWing.toPoint()).name()));
    }

    void theSideViewDrawsTheUpperStagesMotors()
    {
        // The bundled two-stage example: the booster burns the simulation's motor, the sustainer
        // its own (Stage::motorRef, AeroTech J350W, 38 mm). Each is drawn in its stage's mount:
        // the motor's aft end at the mount tube's aft end plus its motor_overhang, its diameter
        // the motor's.
        DesignDocument doc;
        doc.open(uitest::examplePath("two-stage-hpr.loft"));
        LiveAnalysis live(&doc);
        RocketProfileView view(&live);
        view.resize(kSize);
        const auto lay = view.layout(QRectF(QPointF(), QSizeF(kSize)));
        QVERIFY(lay);
        const Motor* j350 = doc.stageMotor(0);
        QVERIFY2(j350, qPrintable(doc.stageMotorError()));
        QVERIFY(QString::fromStdString(j350->designation).contains("J350"));
        const MotorMountInfo mount = findMotorMount(*doc.rocket().child(0));
        QVERIFY(mount.found && mount.tube);
        QCOMPARE(mount.tube->type(), ComponentType::InnerTube);
        const double overhang = mount.tube->prop(InnerTube::MotorOverhang);
        const double tubeAft = mount.tube->absoluteX() + mount.tube->length() + overhang;
        const auto& drawn = live.current().motors;
        QCOMPARE(drawn.size(), size_t(2));
        const auto sustainerMotor = std::find_if(drawn.begin(), drawn.end(), [](const auto& m) { return m.name.contains("J350"); });
        QVERIFY(sustainerMotor != drawn.end());
        QVERIFY2(std::abs(sustainerMotor->foreX_m - (tubeAft - j350->length_m)) < 1e-9,
                 qPrintable(QString("drawn from %1 m, the tube %2 m to %3 m, overhang %4 m, the motor %5 m long")
                                .arg(sustainerMotor->foreX_m).arg(mount.tube->absoluteX()).arg(tubeAft - overhang)
                                .arg(overhang).arg(j350->length_m)));
        QCOMPARE(sustainerMotor->radius_m, 0.5 * j350->diameter_m);
        // On screen: a fifth of its length from its aft end, halfway out from its axis, the
        // motor's grey (110, 110, 110 at 2/3 over the body's 226, 233, 243), not the body.
        const QImage img = renderOf(view);
        const QPointF inMotor = lay->side.at(tubeAft - 0.2 * j350->length_m, 0.25 * j350->diameter_m);
        QVERIFY2(near(img.pixelColor(inMotor.toPoint()), QColor(149, 151, 154), 30),
                 qPrintable(img.pixelColor(inMotor.toPoint()).name()));
    }

    void theAftViewShowsEveryPodAndBooster_data()
    {
        QTest::addColumn<QString>("file");
        QTest::newRow("pods") << "Pods--powered with recovery deployment.ork";
        QTest::newRow("boosters") << "Parallel booster staging.ork";
    }

    void theAftViewShowsEveryPodAndBooster()
    {
        QFETCH(QString, file);
        DesignDocument doc;
        QStringList warnings;
        doc.open(QStringLiteral(LOFT_SHARED_DIR "/openrocket/examples/") + file, &warnings);
        LiveAnalysis live(&doc);
        RocketProfileView view(&live);
        view.resize(kSize);
        const auto lay = view.layout(QRectF(QPointF(), QSizeF(kSize)));
        QVERIFY2(lay, qPrintable(live.current().error));
        const auto drawn = view.aftInstances(*lay);

        // Where each instance of each set of the tree belongs, seen from aft (angles from the top).
        std::vector<QPointF> expected;
        doc.rocket().visit([&](const Component& c) {
            if (!isInstanceSet(c.type()))
                return;
            const auto& set = static_cast<const PodSet&>(c);
            for (int i = 0; i < set.instanceCount(); ++i) {
                const double a = set.instanceAngle_rad(i);
                expected.push_back(lay->aftCentre
                                   + QPointF(std::sin(a), -std::cos(a)) * (set.radialDistance_m() * lay->aftScale));
            }
        });
        QVERIFY(expected.size() >= 2);
        QCOMPARE(drawn.size(), expected.size());
        const QImage img = renderOf(view);
        for (const QPointF& e : expected) {
            bool found = false;
            for (const auto& d : drawn)
                found = found || QLineF(d.centre, e).length() < 0.5;
            QVERIFY2(found, qPrintable(QString("no instance drawn at (%1, %2)").arg(e.x()).arg(e.y())));
        }
        // Each instance's body in the body's colour at its axis (the paper there before pods
        // were drawn from aft); one a few pixels across is all outline.
        int filled = 0;
        for (const auto& d : drawn) {
            QVERIFY(d.radius_px > 1);
            if (d.radius_px < 5)
                continue;
            QVERIFY2(near(img.pixelColor(d.centre.toPoint()), QColor(226, 233, 243), 20),
                     qPrintable(img.pixelColor(d.centre.toPoint()).name()));
            ++filled;
        }
        QVERIFY(filled >= 2);
    }
};

QTEST_MAIN(TestProfileConfigurations)
#include "test_profile_configurations.moc"
