// Geometry and mass of the component model against closed forms:
// volume, wetted (lateral) area and planform area of every nose shape; tube and fin masses;
// the centre-of-mass and inertia sums the BIRD thesis printed wrongly (seed-errata eq. 9, 11)
// and its fin inertia without span (item 11).
#include "NearCompare.h"
#include "model/Assembly.h"
#include "model/BodyOfRevolution.h"
#include "model/BodyTube.h"
#include "model/Design.h"
#include "model/FinSet.h"
#include "model/MassComponent.h"
#include "model/Materials.h"
#include "model/RecoveryDevice.h"
#include "model/NoseCone.h"
#include "model/Shape.h"
#include "util/InputError.h"

#include <QtTest>

#include <cmath>

using namespace loft;

class TestGeometry : public QObject {
    Q_OBJECT
private slots:
    void noseIntegrals_data()
    {
        QTest::addColumn<int>("shape");
        QTest::addColumn<double>("kappa");
        QTest::addColumn<double>("volume");     // closed form, for L = 0.3, R = 0.05
        QTest::addColumn<double>("planform");
        QTest::addColumn<double>("wetted");     // NaN where no closed form is used
        QTest::addColumn<double>("tol");
        const double L = 0.3, R = 0.05;
        // Cone: V = pi R^2 L / 3, planform R L, lateral area pi R sqrt(R^2 + L^2).
        QTest::newRow("conical") << int(NoseShape::Conical) << 0.0 << M_PI * R * R * L / 3 << R * L
                                 << M_PI * R * std::hypot(R, L) << 1e-9;
        // Tangent ogive, rho = (R^2 + L^2) / (2R):
        //   V = pi [L rho^2 - L^3/3 - (rho - R) rho^2 asin(L/rho)]
        //   S = 2 pi rho [L - (rho - R) asin(L/rho)]  (integrate r sqrt(1 + r'^2) with u = L - x)
        //   A = 2 [ (L/2) sqrt(rho^2 - L^2) + (rho^2/2) asin(L/rho) - (rho - R) L ]... as below
        {
            const double rho = (R * R + L * L) / (2 * R);
            const double as = std::asin(L / rho);
            const double V = M_PI * (L * rho * rho - L * L * L / 3 - (rho - R) * rho * rho * as);
            const double S = 2 * M_PI * rho * (L - (rho - R) * as);
            // Planform: 2 * integral_0^L sqrt(rho^2 - u^2) du - 2 (rho - R) L.
            const double circ = 0.5 * (L * std::sqrt(rho * rho - L * L) + rho * rho * as);
            const double A = 2 * circ - 2 * (rho - R) * L;
            QTest::newRow("tangent ogive") << int(NoseShape::Ogive) << 1.0 << V << A << S << 1e-6;
        }
        // Half prolate spheroid, a = L (axis), b = R, e = sqrt(1 - b^2/a^2):
        //   V = 2/3 pi R^2 L, A = pi R L / 2, S = pi b^2 (1 + a/(b e) asin e).
        {
            const double e = std::sqrt(1 - R * R / (L * L));
            const double S = M_PI * R * R * (1 + L / (R * e) * std::asin(e));
            QTest::newRow("ellipsoid") << int(NoseShape::Ellipsoid) << 0.0 << 2.0 / 3 * M_PI * R * R * L
                                       << M_PI * R * L / 2 << S << 1e-4;
        }
        // Power series r = R (x/L)^k: V = pi R^2 L / (2k + 1), A = 2 R L / (k + 1).
        QTest::newRow("power 1/2") << int(NoseShape::PowerSeries) << 0.5 << M_PI * R * R * L / 2
                                   << 2 * R * L / 1.5 << std::nan("") << 1e-3;
        QTest::newRow("power 3/4") << int(NoseShape::PowerSeries) << 0.75 << M_PI * R * R * L / 2.5
                                   << 2 * R * L / 1.75 << std::nan("") << 1e-4;
        // Parabolic series r = R (2 xi - k xi^2)/(2 - k):
        //   V = pi R^2 L (4/3 - k + k^2/5) / (2 - k)^2,  A = 2 R L (1 - k/3) / (2 - k).
        for (double k : {0.5, 0.75, 1.0}) {
            const double V = M_PI * R * R * L * (4.0 / 3 - k + k * k / 5) / ((2 - k) * (2 - k));
            const double A = 2 * R * L * (1 - k / 3) / (2 - k);
            QTest::newRow(qPrintable(QString("parabolic %1").arg(k))) << int(NoseShape::ParabolicSeries) << k
                                                                       << V << A << std::nan("") << 1e-6;
        }
        // Haack series with x = L (1 - cos t)/2: V = pi R^2 L (1/2 + 3C/16).
        QTest::newRow("von karman") << int(NoseShape::Haack) << 0.0 << M_PI * R * R * L / 2
                                    << std::nan("") << std::nan("") << 1e-4;
        QTest::newRow("lv-haack") << int(NoseShape::Haack) << 1.0 / 3 << M_PI * R * R * L * (0.5 + 1.0 / 16)
                                  << std::nan("") << std::nan("") << 1e-4;
    }

    void noseIntegrals()
    {
        QFETCH(int, shape);
        QFETCH(double, kappa);
        QFETCH(double, volume);
        QFETCH(double, planform);
        QFETCH(double, wetted);
        QFETCH(double, tol);
        const double L = 0.3, R = 0.05;
        const auto r = [&](double x) { return noseRadius(static_cast<NoseShape>(shape), kappa, L, R, x); };
        QCOMPARE(r(0.0), 0.0);
        LOFT_COMPARE_REL(r(L), R, 1e-12);
        const RevolutionIntegrals in = integrateProfile(r, L, 2000);
        LOFT_COMPARE_REL(in.volume_m3, volume, tol);
        if (!std::isnan(planform))
            LOFT_COMPARE_REL(in.planformArea_m2, planform, tol);
        if (!std::isnan(wetted))
            LOFT_COMPARE_REL(in.wettedArea_m2, wetted, tol);
    }

    void conicalCentroids()
    {
        // Solid cone: volume centroid 3L/4 from the tip; triangle planform centroid at 2L/3.
        const double L = 0.4, R = 0.05;
        const auto r = [&](double x) { return noseRadius(NoseShape::Conical, 0, L, R, x); };
        const RevolutionIntegrals in = integrateProfile(r, L, 400);
        LOFT_COMPARE_REL(in.volumeCentroid_m, 0.75 * L, 1e-9);
        LOFT_COMPARE_REL(in.planformCentroid_m, 2.0 / 3 * L, 1e-9);
    }

    void solidConeMass()
    {
        // Solid cone: m = rho pi R^2 L / 3, CG 3L/4 from the tip, Ixx = 3 m R^2 / 10,
        // Iyy about the CG = 3 m (R^2/20 + L^2/80).
        NoseCone n;
        const double L = 0.3, R = 0.04, rho = 1000;
        n.setProperty(NoseCone::ShapeP, double(NoseShape::Conical));
        n.setProperty(NoseCone::Length, L);
        n.setProperty(NoseCone::BaseRadius, R);
        n.setProperty(NoseCone::Filled, 1);
        n.setProperty(NoseCone::ShoulderLength, 0);
        n.setProperty(Component::DensityP, rho);
        const MassProperties m = n.massProperties();
        const double mass = rho * M_PI * R * R * L / 3;
        LOFT_COMPARE_REL(m.mass_kg, mass, 1e-6);
        LOFT_COMPARE_REL(m.cg_m, 0.75 * L, 1e-6);
        LOFT_COMPARE_REL(m.ixx_kgm2, 0.3 * mass * R * R, 1e-5);
        LOFT_COMPARE_REL(m.iyy_kgm2, 3 * mass * (R * R / 20 + L * L / 80), 1e-5);
    }

    void tubeMass()
    {
        BodyTube t;
        t.setProperty(BodyTube::Length, 1.2);
        t.setProperty(BodyTube::OuterRadius, 0.05);
        t.setProperty(BodyTube::Thickness, 0.002);
        t.setProperty(Component::DensityP, 1850);
        const MassProperties m = t.massProperties();
        const double mass = 1850 * M_PI * (0.05 * 0.05 - 0.048 * 0.048) * 1.2;
        LOFT_COMPARE_REL(m.mass_kg, mass, 1e-12);
        LOFT_COMPARE_REL(m.iyy_kgm2, mass * ((0.05 * 0.05 + 0.048 * 0.048) / 4 + 1.44 / 12), 1e-12);
    }

    void parachuteMassIsCanopyPlusShroudLines()
    {
        // OpenRocket's parachute mass: canopy area x surface density + line count x line length x
        // the line material's linear density. By hand, a 0.9 m ripstop canopy (0.067 kg/m2) with
        // 8 lines of 0.75 m braided nylon 3 mm (0.0035 kg/m):
        //   pi/4 0.81 m2 x 0.067 kg/m2 = 0.042624 kg;  8 x 0.75 m x 0.0035 kg/m = 0.021 kg.
        const Material* line = findMaterial(MaterialKind::Line, "Braided nylon (3 mm, 1/8 in)");
        QVERIFY(line);
        QCOMPARE(line->density, 0.0035);
        Parachute p;
        p.setProperty(Parachute::Diameter, 0.9);
        p.setProperty(Component::DensityP, 0.067);
        p.setProperty(Parachute::LineCount, 8);
        p.setProperty(Parachute::LineLength, 0.75);
        p.setProperty(Parachute::LineDensity, line->density);
        p.setMaterialName(Parachute::LineDensity, line->name);
        LOFT_COMPARE_REL(p.massProperties().mass_kg, M_PI / 4 * 0.81 * 0.067 + 8 * 0.75 * 0.0035, 1e-12);
        LOFT_COMPARE_ABS(p.massProperties().mass_kg, 0.063624, 1e-6);
        // The line material's name is its own, beside the canopy's; a clone keeps both.
        p.setMaterialName("Ripstop nylon");
        const auto copy = p.clone();
        QCOMPARE(copy->materialName(), std::string("Ripstop nylon"));
        QCOMPARE(copy->materialName(Parachute::LineDensity), std::string("Braided nylon (3 mm, 1/8 in)"));
        MaterialKind kind;
        QVERIFY(materialKindOf(p.props().specs()[Parachute::LineDensity].quantity, &kind));
        QCOMPARE(kind, MaterialKind::Line);
        QCOMPARE(materialKey("line_density"), std::string("line_material"));
        QCOMPARE(materialKey("density"), std::string("material"));
        QCOMPARE(materialKey("diameter"), std::string());
    }

    void massSumsNeedComponentMass()
    {
        // seed-errata eq. 9 and 11: Z_cm = (1/M) sum m_c (Z_c + z_cm,c); the inertia about the
        // common CG is sum (I_c + m_c d_c^2), NOT divided by M.
        MassProperties a{2.0, 0.1, 0.0, 0.5};
        MassProperties b{1.0, 0.7, 0.0, 0.2};
        const MassProperties s = a + b;
        LOFT_COMPARE_REL(s.cg_m, (2.0 * 0.1 + 1.0 * 0.7) / 3.0, 1e-15);
        const double cg = s.cg_m;
        LOFT_COMPARE_REL(s.iyy_kgm2, 0.5 + 2.0 * (0.1 - cg) * (0.1 - cg) + 0.2 + 1.0 * (0.7 - cg) * (0.7 - cg), 1e-14);
    }

    void finInertiaIncludesSpan()
    {
        // seed-errata 11: a fin's inertia must include its span. A single rectangular fin
        // (chord c, span s, on a body of radius R) has roll inertia m ((R + s/2)^2 + s^2/12)
        // about the rocket axis; BIRD's box of thickness x root chord would give ~ m (t^2 + c^2)/12.
        auto tube = std::make_unique<BodyTube>();
        tube->setProperty(BodyTube::OuterRadius, 0.05);
        auto fins = std::make_unique<TrapezoidalFinSet>();
        const double c = 0.2, s = 0.1, t = 0.004, rho = 600;
        fins->setProperty(FinSet::FinCount, 1);
        fins->setProperty(TrapezoidalFinSet::RootChord, c);
        fins->setProperty(TrapezoidalFinSet::TipChord, c);
        fins->setProperty(TrapezoidalFinSet::Span, s);
        fins->setProperty(TrapezoidalFinSet::Sweep, 0);
        fins->setProperty(FinSet::Thickness, t);
        fins->setProperty(Component::DensityP, rho);
        Component& f = tube->addChild(std::move(fins));
        const MassProperties m = f.massProperties();
        const double mass = rho * c * s * t;
        LOFT_COMPARE_REL(m.mass_kg, mass, 1e-12);
        LOFT_COMPARE_REL(m.ixx_kgm2, mass * (std::pow(0.05 + s / 2, 2) + s * s / 12), 1e-4);
    }

    void finPlanformOfTrapezoid()
    {
        TrapezoidalFinSet f;
        f.setProperty(TrapezoidalFinSet::RootChord, 0.2);
        f.setProperty(TrapezoidalFinSet::TipChord, 0.1);
        f.setProperty(TrapezoidalFinSet::Span, 0.12);
        f.setProperty(TrapezoidalFinSet::Sweep, 0.1);
        const FinPlanform p = f.planform();
        LOFT_COMPARE_REL(p.area_m2, 0.5 * (0.2 + 0.1) * 0.12, 1e-12);
        LOFT_COMPARE_REL(p.span_m, 0.12, 1e-12);
        LOFT_COMPARE_REL(p.rootChord_m, 0.2, 1e-12);
        LOFT_COMPARE_REL(p.chordAt(0.06), 0.15, 1e-9);
        LOFT_COMPARE_REL(p.leadingEdgeAt(0.06), 0.05, 1e-9);
        // Trapezoid centroid height: s (Cr + 2 Ct) / (3 (Cr + Ct)).
        LOFT_COMPARE_REL(p.centroidY_m, 0.12 * (0.2 + 0.2) / (3 * 0.3), 1e-12);
    }

    void invalidValuesNameTheField()
    {
        TrapezoidalFinSet f;
        try {
            f.setProperty(TrapezoidalFinSet::Span, 0.0);
            QFAIL("zero span accepted");
        } catch (const InputError& e) {
            QVERIFY(std::string(e.what()).find("Span") != std::string::npos);
        }
        BodyTube t;
        QVERIFY_THROWS_EXCEPTION(InputError, t.setProperty(BodyTube::OuterRadius, 0.0));
        QVERIFY_THROWS_EXCEPTION(InputError, t.setProperty(BodyTube::Length, -1.0));
        QVERIFY_THROWS_EXCEPTION(InputError, t.setProperty(BodyTube::Length, std::nan("")));
    }

    void stackingAndPositions()
    {
        Design d;
        Component& stage = *d.rocket->child(0);
        auto nose = std::make_unique<NoseCone>();
        nose->setProperty(NoseCone::Length, 0.3);
        stage.addChild(std::move(nose));
        auto tube = std::make_unique<BodyTube>();
        tube->setProperty(BodyTube::Length, 1.0);
        Component& body = stage.addChild(std::move(tube));
        auto fins = std::make_unique<TrapezoidalFinSet>();  // bottom-aligned by default
        Component& f = body.addChild(std::move(fins));
        LOFT_COMPARE_REL(body.absoluteX(), 0.3, 1e-15);
        LOFT_COMPARE_REL(f.absoluteX(), 0.3 + 1.0 - 0.1, 1e-12);
        LOFT_COMPARE_REL(d.rocket->length(), 1.3, 1e-15);
        QVERIFY(!body.canHaveChild(ComponentType::NoseCone));
        QVERIFY_THROWS_EXCEPTION(InputError, body.addChild(std::make_unique<NoseCone>()));
        const RocketGeometry g = buildGeometry(*d.rocket);
        QCOMPARE(g.body.size(), size_t(2));
        QCOMPARE(g.fins.size(), size_t(1));
        LOFT_COMPARE_REL(g.length_m, 1.3, 1e-15);
    }

    // Fins on a nose cone (as OpenRocket allows): bottom-aligned 0.1 m root on a 0.3 m cone of
    // base radius 0.05 m, root leading edge at x = 0.2 m, where the cone's radius is
    // 0.05 x 0.2 / 0.3 = 0.033333 m: the body radius of the fin-body interference (eq. 3.56).
    // The fin set's rotation reaches the geometry.
    void finsOnANoseCone()
    {
        Design d;
        Component& stage = *d.rocket->child(0);
        auto nose = std::make_unique<NoseCone>();
        nose->setProperty(ShapedBody::ShapeP, static_cast<double>(NoseShape::Conical));
        nose->setProperty(NoseCone::Length, 0.3);
        nose->setProperty(NoseCone::BaseRadius, 0.05);
        Component& cone = stage.addChild(std::move(nose));
        auto fins = std::make_unique<TrapezoidalFinSet>();
        fins->setProperty(TrapezoidalFinSet::RootChord, 0.1);
        fins->setProperty(FinSet::Rotation, 0.5);
        cone.addChild(std::move(fins));
        const RocketGeometry g = buildGeometry(*d.rocket);
        QCOMPARE(g.fins.size(), size_t(1));
        LOFT_COMPARE_ABS(g.fins[0].xRootLeadingEdge_m, 0.2, 1e-12);
        LOFT_COMPARE_ABS(g.fins[0].bodyRadius_m, 0.05 * 0.2 / 0.3, 1e-12);
        LOFT_COMPARE_ABS(g.fins[0].rotation_rad, 0.5, 1e-15);
        QVERIFY(g.fins[0].mountId != 0);
    }
};

QTEST_APPLESS_MAIN(TestGeometry)
#include "test_geometry.moc"
