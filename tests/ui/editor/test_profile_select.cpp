// The profile: a click on a part selects it in the tree (a fin before the tube it sits on, an
// inner part before its body tube), the selection is outlined, and the view from aft shows one
// fin at each of the set's roll angles (fin k of n at 2 pi k / n from the top) and none between.
// A booster's parts are found where they are drawn, beside the body (OpenRocket's parallel
// booster example: two boosters at 0 and 180 degrees, radial distance d): a click on the main
// tube beside a booster picks the main tube, not the smaller booster tube of the same length
// placed on the axis (as before), and a click at d above the axis picks the booster's tube.
#include "commands/SetPropertyCommand.h"
#include "editor/DesignEditorPage.h"
#include "editor/LiveAnalysis.h"
#include "editor/RocketProfileView.h"
#include "UiTestSupport.h"
#include "model/FinSet.h"
#include "model/PodSet.h"

#include <QImage>
#include <QPainter>
#include <QtTest>

#include <cmath>

using namespace loft;
using namespace loft::ui;

class TestProfileSelect : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { uitest::isolateSettings(); }

    void clickingAPartSelectsIt()
    {
        DesignDocument doc;
        doc.open(uitest::examplePath("l2-dual-deploy.loft"));
        DesignEditorPage page(&doc);
        page.resize(1200, 800);
        page.show();
        QVERIFY(QTest::qWaitForWindowExposed(&page));
        RocketProfileView* view = page.profileView();
        int tried = 0;
        doc.rocket().visit([&](const Component& c) {
            const bool wanted = c.isBodyComponent() || dynamic_cast<const FinSet*>(&c);
            if (!wanted)
                return;
            const QRectF r = view->partRect(pathOf(c));
            QVERIFY(!r.isEmpty());
            // The middle of a body part may hold an inner part: click just inside its top edge
            // (and clear of a rail guide standing on it).
            const QPointF at = c.isBodyComponent() ? QPointF(r.center().x(), r.top() + 1.5) : r.center();
            QTest::mouseClick(view, Qt::LeftButton, {}, at.toPoint());
            QVERIFY2(page.selectedComponent() == &c,
                     qPrintable(QString::fromStdString(c.name() + " -> " + (page.selectedComponent() ? page.selectedComponent()->name() : "none"))));
            QCOMPARE(view->selectedPath().value_or(ComponentPath{-1}), pathOf(c));
            ++tried;
        });
        QVERIFY(tried >= 4);
        // A click on empty paper selects nothing new.
        const Component* before = page.selectedComponent();
        QTest::mouseClick(view, Qt::LeftButton, {}, QPoint(2, view->height() - 2));
        QCOMPARE(page.selectedComponent(), before);
    }

    void theAftViewShowsEachFin()
    {
        DesignDocument doc;
        doc.open(uitest::examplePath("estes-alpha-c6.loft"));
        LiveAnalysis analysis(&doc);
        RocketProfileView view(&analysis);
        const QSize size(900, 300);
        view.resize(size);
        QImage img(size, QImage::Format_ARGB32);
        QPainter p(&img);
        view.render(p, QRectF(QPointF(), QSizeF(size)));
        p.end();
        const RocketGeometry& g = analysis.current().geometry;
        QCOMPARE(int(g.fins.size()), 1);
        const FinGeometry& fin = g.fins.front();
        // Sample at mid-span on each fin's radial line and halfway between fins.
        const auto lay = view.layout(QRectF(QPointF(), QSizeF(size)));
        QVERIFY(lay);
        const QPointF c = lay->aftCentre;
        const double s = lay->aftScale;
        const double r = (fin.bodyRadius_m + 0.6 * fin.planform.span_m) * s;
        const QColor finColour(150, 170, 190);
        auto near = [](QColor a, QColor b) {
            return std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) + std::abs(a.blue() - b.blue()) < 40;
        };
        for (int k = 0; k < fin.count; ++k) {
            const double on = 2 * M_PI * k / fin.count, between = on + M_PI / fin.count;
            const QPoint a = (c + r * QPointF(std::sin(on), -std::cos(on))).toPoint();
            const QPoint b = (c + r * QPointF(std::sin(between), -std::cos(between))).toPoint();
            QVERIFY2(near(img.pixelColor(a), finColour), qPrintable(QStringLiteral("fin %1 missing").arg(k)));
            QVERIFY2(!near(img.pixelColor(b), finColour), qPrintable(QStringLiteral("a fin between %1 and %2").arg(k).arg(k + 1)));
        }
    }

    void aBoostersPartsAreFoundBesideTheBody()
    {
        DesignDocument doc;
        doc.open(QStringLiteral(LOFT_SHARED_DIR "/openrocket/examples/Parallel booster staging.ork"));
        LiveAnalysis analysis(&doc);
        RocketProfileView view(&analysis);
        view.resize(1200, 400);
        const PodSet* set = nullptr;
        doc.rocket().visit([&](const Component& c) {
            if (!set && c.type() == ComponentType::BoosterSet)
                set = static_cast<const PodSet*>(&c);
        });
        QVERIFY(set);
        QCOMPARE(set->instanceCount(), 2);
        QCOMPARE(std::cos(set->instanceAngle_rad(0)), 1.0);
        const Component* boosterTube = nullptr;
        for (const auto& c : set->children())
            if (c->type() == ComponentType::BodyTube)
                boosterTube = c.get();
        QVERIFY(boosterTube);
        const Component* mainTube = set->parent();
        QCOMPARE(mainTube->type(), ComponentType::BodyTube);
        const auto lay = view.layout(QRectF(view.rect()));
        QVERIFY(lay);
        // Along the booster's tube, fore of the main fins.
        const double x = boosterTube->absoluteX() + 0.15 * boosterTube->length();
        QCOMPARE(view.partAt(lay->side.at(x, 0.5 * mainTube->outerRadiusAt(0))).value_or(ComponentPath{-1}), pathOf(*mainTube));
        const QRectF r = view.partRect(pathOf(*boosterTube));
        QVERIFY(r.contains(lay->side.at(x, set->radialDistance_m())));
        QVERIFY(!r.contains(lay->side.at(x, 0)));
        QCOMPARE(view.partAt(lay->side.at(x, set->radialDistance_m())).value_or(ComponentPath{-1}), pathOf(*boosterTube));
        // And the lower booster, the mirror image.
        QCOMPARE(view.partAt(lay->side.at(x, -set->radialDistance_m())).value_or(ComponentPath{-1}), pathOf(*boosterTube));
    }

    void everyInstanceOfASetIsFoundWhereItIsDrawn()
    {
        // Three boosters at 0, 120 and 240 deg from the top: seen from the side their axes lie
        // at d and twice at d cos 120 = -d/2 (drawPods). A click on the lower pair's tube finds
        // the tube, and the selection outlines both places; before, only the highest instance
        // and its mirror image at -d were tested, so the boosters drawn at -d/2 were not found.
        DesignDocument doc;
        doc.open(QStringLiteral(LOFT_SHARED_DIR "/openrocket/examples/Parallel booster staging.ork"));
        const auto findSet = [&] {
            const PodSet* found = nullptr;
            doc.rocket().visit([&](const Component& c) {
                if (!found && c.type() == ComponentType::BoosterSet)
                    found = static_cast<const PodSet*>(&c);
            });
            return found;
        };
        QVERIFY(findSet());
        doc.undoStack()->push(new SetPropertyCommand(&doc, PropertyTarget::component(pathOf(*findSet())),
                                                     PodSet::InstanceCountP, false, 3));
        const PodSet* set = findSet();
        QCOMPARE(set->instanceCount(), 3);
        QCOMPARE(set->angleOffset_rad(), 0.0);
        LiveAnalysis analysis(&doc);
        RocketProfileView view(&analysis);
        view.resize(1200, 400);
        const Component* boosterTube = nullptr;
        for (const auto& c : set->children())
            if (c->type() == ComponentType::BodyTube)
                boosterTube = c.get();
        QVERIFY(boosterTube);
        const auto lay = view.layout(QRectF(view.rect()));
        QVERIFY(lay);
        const double d = set->radialDistance_m(), r = boosterTube->outerRadiusAt(0);
        QVERIFY(r < 0.5 * d);  // the lower pair's axis is not inside the mirror image at -d
        const double x = boosterTube->absoluteX() + 0.15 * boosterTube->length();
        QCOMPARE(view.partAt(lay->side.at(x, d)).value_or(ComponentPath{-1}), pathOf(*boosterTube));
        QCOMPARE(view.partAt(lay->side.at(x, -0.5 * d)).value_or(ComponentPath{-1}), pathOf(*boosterTube));
        const std::vector<QRectF> rects = view.partRects(pathOf(*boosterTube));
        QCOMPARE(rects.size(), size_t(2));  // two distinct axes: d, and -d/2 twice
        QVERIFY(rects[0].contains(lay->side.at(x, d)));
        QVERIFY(rects[1].contains(lay->side.at(x, -0.5 * d)));
        QVERIFY(!rects[1].contains(lay->side.at(x, 0)));  // each rectangle holds its own instance only
    }
};

QTEST_MAIN(TestProfileSelect)
#include "test_profile_select.moc"
