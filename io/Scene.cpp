#include "io/Scene.hpp"

#include "core/Kernel.hpp"
#include "core/Lattice.hpp"
#include "io/ParameterTools.hpp"
#include "physics/FreeSurface.hpp"
#include "physics/ModuleRegistry.hpp"
#include "physics/Operators.hpp"
#include "physics/Simulation.hpp"
#include "solvers/PressureSolver.hpp"

#include <Teuchos_Array.hpp>
#include <Teuchos_StandardParameterEntryValidators.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#ifndef PLUNGE_PARAMETER_LISTS_DIR
#define PLUNGE_PARAMETER_LISTS_DIR "parameter-lists"
#endif

namespace plunge {

using Teuchos::Array;
using Teuchos::ParameterList;
using Teuchos::RCP;
using Teuchos::rcp;

namespace {
RCP<Teuchos::StringValidator> oneOf(const std::vector<std::string>& names) {
  return rcp(new Teuchos::StringValidator(Teuchos::Array<std::string>(names.begin(), names.end())));
}
RCP<Teuchos::EnhancedNumberValidator<double>> atLeast(double lo, double hi = HUGE_VAL) {
  auto v = rcp(new Teuchos::EnhancedNumberValidator<double>());
  v->setMin(lo);
  if (hi != HUGE_VAL) v->setMax(hi);
  return v;
}
RCP<Teuchos::EnhancedNumberValidator<int>> intRange(int lo, int hi) {
  return rcp(new Teuchos::EnhancedNumberValidator<int>(lo, hi));
}
Array<double> vec(std::initializer_list<double> v) { return Array<double>(v.begin(), v.end()); }
}  // namespace

std::string parameterListsDirectory() { return PLUNGE_PARAMETER_LISTS_DIR; }

std::vector<std::string> snapshotFieldNames() {
  return {"position", "velocity", "pressure", "density", "kind", "body", "id"};
}

std::vector<std::string> splitFieldList(const std::string& list) {
  std::vector<std::string> names;
  std::string item;
  std::stringstream ss(list);
  while (std::getline(ss, item, ',')) {
    std::stringstream words(item);
    for (std::string w; words >> w;) names.push_back(w);
  }
  return names;
}

RCP<const ParameterList> blockValidParameters(int dim) {
  auto make = [](int dim) {
    // Vector defaults with one entry per dimension.
    auto vec = [dim](double x, double y) {
      Array<double> a;  // (not a{x, y}: that is Teuchos::Array's (size, value) constructor)
      a.push_back(x);
      a.push_back(y);
      if (dim == 3) a.push_back(y);
      return a;
    };
    auto b = rcp(new ParameterList("Block"));
    b->set("Kind", "Fluid",
           "Fluid: fill the shape with fluid (not beyond a wall's surface); Wall: a container, layers of wall "
           "particles outside the shape (a Box's Walled Faces, an Ellipsoid all round), the fluid inside; "
           "Body: a rigid body of the shape, made of particles, moved as a whole by the fluid's force (it "
           "displaces the fluid where they overlap)",
           oneOf({"Fluid", "Wall", "Body"}));
    b->set("Shape", "Box", "Box (Lower/Upper Corner) or Ellipsoid (Centre/Semi-Axes: ellipse in 2D)",
           oneOf({"Box", "Ellipsoid"}));
    auto list = [](std::initializer_list<double> v) { return Array<double>(v.begin(), v.end()); };
    b->set("Density", 1000.0, "Body: density of the body's material [kg/m^3] (its mass = density x the particles' volume)",
           atLeast(1e-6));
    b->set("Initial Angular Velocity", dim == 2 ? list({0.0}) : list({0.0, 0.0, 0.0}),
           "Body: angular velocity at t = 0 [rad/s]: {omega} in 2D (counter-clockwise positive), "
           "{wx, wy, wz} in 3D");
    b->set("Orientation", dim == 2 ? list({0.0}) : list({0.0, 0.0, 1.0, 0.0}),
           "Body: rotation of the shape from its axes [degrees]: {angle} of the first semi-axis from x in 2D, "
           "{axis x, axis y, axis z, angle} in 3D (the shape's Lower/Upper Corner or Semi-Axes are before it)");
    b->set("Motion", "Free",
           "Body: Free (moved by the fluid's force, gravity and contacts) or Prescribed (keeps its Initial "
           "Velocity and Initial Angular Velocity, e.g. entry at constant speed; the force is still measured)",
           oneOf({"Free", "Prescribed"}));
    b->set("Settling", "Held",
           "Body, while the scene settles (Time Stepping/Settling Time): Held (a fixed solid at its place, at "
           "rest) or Free (it settles with the pool: moved by the fluid and gravity, its velocity damped like "
           "the fluid's; a floating body finds its discrete equilibrium); both take their Initial Velocity "
           "and spin at t = 0",
           oneOf({"Held", "Free"}));
    b->set("Fixed Degrees Of Freedom", "",
           "Body: velocity components held at their initial value, from: x y rotation (2D), x y z rx ry rz "
           "rotation (3D); e.g. \"x rotation\" lets a body move only vertically");
    b->set("Layout", "Lattice",
           "Body: its particles from the scene's lattice inside the shape (Lattice: staircase surface) or "
           "Conforming: layers that follow the surface at the particle spacing, the interior from the lattice "
           "(ellipses in 2D, spheres in 3D; a box's is its lattice fitted to its edges)",
           oneOf({"Lattice", "Conforming"}));
    b->set("Conforming Layers", 0,
           "Body, Layout = Conforming: number of surface-following layers (0: as many as the kernel support "
           "reaches, plus one)",
           intRange(0, 100));
    b->set("Equivalent Entry Speed", 0.0,
           "Body: when > 0, the Initial Velocity's magnitude is set so that the body's kinetic energy, "
           "translation + rotation (its particles' mass and inertia), equals 1/2 M U^2 of this speed U "
           "without spin: a spinning body enters with the energy of the non-spinning one [m/s] (0: Initial "
           "Velocity as given)",
           atLeast(0.0));
    b->set("Viscosity Factor", 1.0,
           "Body: its particles' viscosity in the viscous term, as a multiple of the fluid's (the paper gives "
           "body particles a high viscosity so that a spinning body drags the water)",
           atLeast(0.0));
    b->set("Probes", Array<double>(),
           "Body: further pressure probes, points in the body's frame about the shape's centre, flattened "
           "({x1, y1, x2, y2, ...}); the first probe, always there, is the lowest surface point at t = 0");
    b->set("Lower Corner", vec(0.0, 0.0), "Box: lower corner [m], one entry per dimension");
    b->set("Upper Corner", vec(1.0, 1.0), "Box: upper corner [m], one entry per dimension");
    b->set("Centre", vec(0.0, 0.0), "Ellipsoid: centre [m]");
    b->set("Semi-Axes", vec(1.0, 1.0), "Ellipsoid: semi-axes [m] (all equal: circle/sphere)");
    b->set("Initial Velocity", vec(0.0, 0.0), "Fluid: uniform initial velocity [m/s]");
    b->set("Initial Strain Rate", vec(0.0, 0.0),
           "Fluid: adds u_d += rate_d * (x_d - centre_d) (e.g. {-100, 100} for the elliptical drop) [1/s]");
    b->set("Velocity Field", "Linear",
           "Fluid: Linear (Initial Velocity + Initial Strain Rate) or Taylor-Green: u = -U cos(kx) sin(ky), "
           "v = U sin(kx) cos(ky) with U = Initial Velocity[0], k = 2 pi / (box width), about the box's lower corner",
           oneOf({"Linear", "Taylor-Green"}));
    b->set("Layers", 3, "Wall: number of wall-particle layers (the kernel support needs >= 2h/dx)",
           intRange(1, 20));
    b->set("Walled Faces", "left right bottom",
           "Wall, Shape = Box: faces of the box that carry walls (the others are open), from: left right "
           "bottom top front back (x-, x+, y-, y+ in 2D; y-/y+ are front/back and bottom/top are z-/z+ in 3D)");
    return RCP<const ParameterList>(b);
  };
  static const RCP<const ParameterList> valid[2] = {make(2), make(3)};
  return valid[dim == 3];
}

RCP<const ParameterList> sceneValidParameters() {
  static RCP<const ParameterList> valid = [] {
    auto s = rcp(new ParameterList("Scene"));
    s->set("Name", "scene", "Short name of the case, used in output");

    ParameterList& dom = s->sublist("Domain", false, "The box every particle must stay in");
    dom.set("Dimension", 2, "2 or 3", intRange(2, 3));
    dom.set("Lower Corner", vec({-1.0, -1.0}), "Lower corner of the domain [m]");
    dom.set("Upper Corner", vec({1.0, 1.0}), "Upper corner of the domain [m]");
    dom.set("Periodic", "", "Periodic axes, from: x y z (e.g. \"x y\"); empty for none");

    ParameterList& fl = s->sublist("Fluid", false, "Fluid properties");
    fl.set("Density", 1000.0, "Reference density rho0 [kg/m^3]", atLeast(1e-12));
    fl.set("Viscosity", 1.0e-3, "Dynamic viscosity mu [Pa s]; 0 = inviscid", atLeast(0.0));
    fl.set("Gravity", vec({0.0, -9.81}), "Body force per unit mass [m/s^2], one entry per dimension");

    ParameterList& geo = s->sublist("Geometry", false, "Particles of the scene, all on one lattice");
    geo.set("Particle Spacing", 0.02, "Lattice spacing dx [m]", atLeast(1e-9));
    geo.set("Lattice", "Square",
            "Square: points (i + 1/2) dx from each block's lower corner, volume dx^Dim each; Hexagonal "
            "(2D): the triangle lattice, rows ~0.93 dx and columns ~1.07 dx apart, odd rows offset by half "
            "a column, fitted by under 1 % to the first fluid box (whole rows, its exact area), volume "
            "= cell area each; Face Centred Cubic (3D): the close-packed lattice in its cube axes, layers "
            "0.79 dx apart, fitted to the first fluid box (an even number of steps along a periodic axis, "
            "which that box must span), volume dx^3 each; Body Centred Tetragonal (3D): the same construction "
            "with its square layers c/2 apart for the Axial Ratio c/a (sqrt(2): face-centred cubic), fitted "
            "likewise; Close Packed Layers (3D): the face-centred cubic lattice with its "
            "close-packed planes horizontal (triangle-lattice layers 0.92 dx apart, stacked A B C), fitted "
            "likewise. On the staggered lattices "
            "particles sit in the hollows of the layer below, which keeps layers at rest from sliding "
            "(examples/hydrostatic_tank)",
            oneOf(latticeNames()));
    geo.set("Axial Ratio", 1.8,
            "Body Centred Tetragonal: c/a, twice the layer spacing over the square layers' edge (sqrt(2) = 1.414: "
            "face-centred cubic, 1: body-centred cubic); at 1.8 with Wendland C4 at h = 2 dx the layers under a "
            "free surface have the Shepard sums of the 2D hexagonal tank and resist sliding "
            "(examples/hydrostatic_tank, where a walled 3D tank still moves)",
            atLeast(0.5, 4.0));
    ParameterList& blocks = geo.sublist(
        "Blocks", false,
        "One sublist per block, any name; each as in the block reference (Kind, Shape, ...)");
    blocks.disableRecursiveValidation();

    ParameterList& k = s->sublist("Kernel", false, "SPH smoothing kernel");
    k.set("Type", "Wendland C2", "Kernel function", oneOf(kernelNames()));
    k.set("Smoothing Length Factor", 1.5,
          "h = factor * dx (1.5 beat 1.3 for Wendland C2 and the cubic spline in ISPH-NOTES)",
          atLeast(0.5, 4.0));

    ParameterList& fs = s->sublist("Free Surface", false, "Free-surface condition of the pressure equation");
    fs.set("Method", "Nair-Tomar",
           "Nair-Tomar: missing neighbours at p = 0 on the PPE diagonal (no surface marking); "
           "Density, Shepard, Div r, Neighbour Count: detect surface particles, p = 0 on them; None",
           oneOf(freeSurfaceMethodNames()));
    fs.set("Support Threshold", 0.95,
           "Nair-Tomar: a fluid particle is corrected when its Shepard sum is below this", atLeast(0.0, 2.0));
    fs.set("Transition Width", 0.02,
           "Nair-Tomar: Shepard-sum band below the Support Threshold over which a row blends from the "
           "interior diagonal to the full-support value K (0: a sharp switch, which kicks a particle "
           "each time it drifts across the threshold)",
           atLeast(0.0, 0.5));
    fs.set("Full Support Value", "Integral",
           "Nair-Tomar: the full-support diagonal from the continuous integral (default: more accurate "
           "with the 0.95 threshold, see README) or the lattice sum",
           oneOf(fullSupportValueNames()));
    fs.set("Wall Correction", true,
           "Nair-Tomar: wall particles whose fluid side is cut by the free surface (walls above the water) "
           "also get the missing fluid neighbours at p = 0 on their diagonal, so they do not push on the "
           "surface fluid");
    fs.set("Detection Threshold", 0.0,
           "Detection criteria: a particle is on the surface below this; 0 = the criterion's default "
           "(Density 0.99, Shepard 0.97, Div r Dim-0.5, Neighbour Count 0.8)",
           atLeast(0.0));

    ParameterList& pr = s->sublist("Pressure", false, "SPH operators of the projection step");
    pr.set("Divergence Form", "Corrected",
           "Velocity divergence on the PPE right-hand side: Non-Conservative (Eq. 11), Conservative "
           "(Eq. 10), Corrected (renormalised, exact for linear fields; 3 % vs 70-110 % drop error)",
           oneOf(divergenceFormNames()));
    pr.set("Gradient Form", "Symmetric", "Pressure gradient in the bulk (Symmetric = Eq. 5)",
           oneOf(gradientFormNames()));
    pr.set("Surface Gradient Form", "Zero Ambient",
           "Pressure gradient at particles the free-surface condition corrects", oneOf(gradientFormNames()));
    pr.set("Wall Pressure", "Laplacian",
           "Solid rows of the PPE (walls, and bodies with the Solid coupling): Laplacian (Koshizuka: solids "
           "solve the same equation, symmetric matrix) or Extrapolated (Adami et al. 2012: p_w = Shepard "
           "average of the fluid's p + rho (g - a_w).(x_w - x_f), a_w a body's centripetal acceleration, "
           "hydrostatically exact; the matrix is not symmetric: use BiCGStab or GMRES)",
           oneOf({"Laplacian", "Extrapolated"}));
    pr.set("Wall Divergence", "Non-Conservative",
           "Velocity divergence on wall rows: Non-Conservative (Eq. 11), Zero (no source in the wall) or "
           "Same As Fluid (the Divergence Form)",
           oneOf({"Non-Conservative", "Zero", "Same As Fluid"}));
    pr.set("Dry Wall Gradient", "Air",
           "With a free surface: wall particles at ambient pressure (p <= 0, above the water) in the "
           "Symmetric pressure gradient of a fluid particle. Air: skipped, like the missing neighbours "
           "beyond the free surface (no sideways push where the surface meets a wall); Wall: they push "
           "with the particle's own pressure",
           oneOf({"Air", "Wall"}));
    pr.set("Density Relaxation", 0.0,
           "alpha of the density-invariance source (Asai et al. 2012 style): fluid rows whose support is "
           "full (the row and all its fluid neighbours Interior) solve for div u^{n+1} = -alpha/dt (1 - S/S0), "
           "S the Shepard sum, S0 its full-lattice value, so particle volumes drift back to the initial "
           "spacing instead of accumulating the projection's volume error (0: div u^{n+1} = 0 only)",
           atLeast(0.0, 1.0));
    pr.set("Clamp Wall Suction", true,
           "Clip negative wall pressures to 0 before the pressure gradient (a wall cannot pull fluid)");
    pr.set("Clamp Fluid Suction", false,
           "Clip negative fluid pressures to 0 before the pressure gradient. Where tension is numerical "
           "(ambient 0, no cavitation model) the Symmetric gradient turns it into attraction: particles "
           "clump and are thrown off (elliptical drop tips at dx = 0.0125). Off by default: sub-ambient "
           "pressure can be physical (the lee side of a body entering water). Snapshots show the clipped pressure");
    pr.set("Laplacian Eta", kDefaultEtaOverH,
           "eta / h of F_ab = r.gradW / (r^2 + eta^2) in the PPE Laplacian (0.1 = Cummins & Rudman; it "
           "biases the Laplacian by -1.5 % at h = 1.5 dx)",
           atLeast(1e-6, 0.5));

    ParameterList& ph = s->sublist("Physics", false, "Modules composed into the step");
    ph.set("Modules", "Body Force, Viscosity, Free Surface, Pressure Projection, Walls",
           "Comma-separated physics modules, any of: " + [] {
             std::string all;
             for (const auto& n : moduleNames()) all += (all.empty() ? "" : ", ") + n;
             return all;
           }() + ". A module not named costs nothing.");
    ph.sublist("Body Force", false, "Module 'Body Force'")
        .set("Ramp Time", 0.0, "Gravity is ramped in over this time [s] (0: applied at once)", atLeast(0.0));
    ParameterList& vi = ph.sublist("Viscosity", false, "Module 'Viscosity' (Morris et al. 1997)");
    vi.set("Wall Velocity", "Mirror",
           "Wall particles in the viscous term: Mirror (Morris' extrapolation, no-slip on the wall face) "
           "or Zero (u = 0 on the wall particles, no-slip half a spacing inside the wall)",
           oneOf({"Mirror", "Zero"}));
    vi.set("Mirror Limit", 10.0,
           "Largest mirror factor beta = 1 + d_wall / d_fluid (Morris used 1.5; 10 keeps 3 layers exact, "
           "which the Poiseuille case needs for 1 %)",
           atLeast(1.0, 100.0));
    vi.set("Body Velocity", "Rigid",
           "Body particles in the viscous term: Rigid (their rigid velocity, with the body's Viscosity Factor) "
           "or Mirror (the wall's mirror extrapolation with the distances to the body's surface)",
           oneOf({"Rigid", "Mirror"}));
    ph.sublist("Walls", false, "Module 'Walls'")
        .set("No Penetration", true,
             "Fluid particles that pass a walled face are put back on it and lose their velocity into "
             "the wall (a kinematic safeguard where the wall pressure alone does not hold them)");
    ParameterList& sh = ph.sublist("Shifting", false, "Module 'Shifting' (Lind et al. 2012)");
    sh.set("Coefficient", 2.0, "A in D = A h |u|max dt", atLeast(0.0, 100.0));
    sh.set("Surface Threshold", 0.95,
           "Particles with a Shepard sum below this shift only along the surface", atLeast(0.0, 2.0));
    sh.set("Maximum Shift", 0.1, "Largest shift per step, in particle spacings", atLeast(0.0, 1.0));
    sh.set("Correct Velocity", false,
           "Carry the velocity to the shifted position, u += (dr . grad) u (Lind et al. 2012), with the "
           "renormalised gradient (exact for linear u). Measured: Taylor-Green L1 error 1.58 % -> 1.06 % "
           "but decay rate 0.58 % -> 0.72 %; dam-break front 10.8 % -> 11.5 % ahead; off by default");

    ParameterList& rb = s->sublist("Rigid Bodies", false, "Settings shared by the Kind = Body blocks");
    rb.set("Contact Distance", 1.0,
           "A body particle closer than this many particle spacings to a wall particle or another body's "
           "particle is in contact: an impulse at the mean contact point along the mean contact normal "
           "removes the approach speed there",
           atLeast(0.0, 5.0));
    rb.set("Added Mass Stabilisation", 1.0,
           "c of (M + m~) A^{n+1} = F + m~ A^n for the fluid's force F on a body, m~ = c max(0, rho_water V - M) "
           "(the water it displaces beyond its own mass): damps the step-to-step oscillation of the Solid "
           "coupling once the added mass exceeds the body's mass (light bodies); a steady force, gravity and "
           "bodies as dense as the water are unchanged; 0: plain explicit update",
           atLeast(0.0, 10.0));
    rb.set("Pressure Coupling", "Solid",
           "How body particles take part in the pressure equation. Solid (the paper): like wall particles "
           "with the body's rigid velocity, never free-surface corrected; explicit, light bodies need the Added "
           "Mass Stabilisation. Passive Fluid (Koshizuka et al. 1998): as fluid of the body's density with "
           "u* = u^n + dt g (implicit added mass), but the PPE lets the body deform: the Greenhow & Lin "
           "cylinder went 11 % of D deeper than with Solid (examples/greenhow_lin/README.md)",
           oneOf({"Solid", "Passive Fluid"}));
    rb.set("No Penetration", true,
           "Fluid particles that move inside a body's surface are put back on it and lose their velocity into "
           "the body (relative to its surface): the bodies' counterpart of Physics/Walls/No Penetration");
    rb.set("Contact Restitution", 0.0, "Fraction of the approach speed a contact returns (0: inelastic)",
           atLeast(0.0, 1.0));

    ParameterList& ts = s->sublist("Time Stepping", false, "Time integration");
    ts.set("End Time", 1.0, "Simulated time to reach [s]", atLeast(0.0));
    ts.set("Maximum Steps", 0, "Stop after this many steps (0: no limit)", intRange(0, 2000000000));
    ts.set("Mode", "Adaptive", "Fixed: dt = Time Step; Adaptive: the smallest of the limits below",
           oneOf({"Fixed", "Adaptive"}));
    ts.set("Time Step", 1e-4, "Fixed time step [s]", atLeast(1e-12));
    ts.set("Maximum Time Step", 1e-3, "Adaptive: upper bound of dt [s]", atLeast(1e-12));
    ts.set("Minimum Time Step", 1e-8,
           "Adaptive: a step below this stops the run as unstable (naming the fastest particle) [s]",
           atLeast(0.0));
    ts.set("CFL Factor", 0.2, "Adaptive: dt <= factor h / |u|max", atLeast(1e-6, 10.0));
    ts.set("Viscous Factor", 0.125, "Adaptive: dt <= factor h^2 / nu", atLeast(1e-6, 10.0));
    ts.set("Force Factor", 0.25, "Adaptive: dt <= factor sqrt(h / |g|)", atLeast(1e-6, 10.0));
    ts.set("Settling Time", 0.0,
           "Before t = 0 the scene runs this long with its fluid velocities damped (the clock starts at "
           "-Settling Time), then continues from rest at t = 0: the fluid starts from its discrete equilibrium "
           "instead of the initial lattice, e.g. a pool before a body enters it [s] (0: no settling)",
           atLeast(0.0));
    ts.set("Settling Damping Time", 0.1,
           "While settling, fluid velocities decay as exp(-dt / this) each step; about 1 / (2 omega) of the "
           "slowest wave of the scene damps it critically [s]",
           atLeast(1e-9));

    ParameterList& par = s->sublist("Parallel", false,
                                    "Distributed runs (mpirun -np N plunge run SCENE): each rank owns the particles of its "
                                    "part of space (core/Partition.hpp); no effect on one rank");
    par.set("Rebalance Imbalance", 1.1,
            "Cut space anew when the largest rank's work exceeds the mean by this factor", atLeast(1.0));
    par.set("Solid Work", 1.0,
            "The work of a wall or body particle in a step, that of a fluid particle being 1 (no predictor, "
            "correction or shifting of its own): space is cut into equal shares of work (3D tank, 2 ranks: 1.0 "
            "25.4 s, 0.6 27.2 s, 0.4 26.9 s for 10 steps)",
            atLeast(0.0, 1.0));

    ParameterList& out = s->sublist("Output", false, "What the run writes");
    out.set("Directory", "output", "Output folder (the command line's --output wins)");
    out.set("Snapshot Interval", 0.0, "Write a particle snapshot every this much simulated time [s] (0: none)",
            atLeast(0.0));
    out.set("Snapshot Every Steps", 0, "Write a particle snapshot every N steps (0: none)", intRange(0, 2000000000));
    out.set("Fields", "position, velocity, pressure, density, kind, body, id",
            "Particle fields the snapshots hold (comma separated; position is always written)");
    out.set("Progress Interval", 2.0, "Seconds of wall clock between progress lines", atLeast(0.0));
    out.set("Checkpoint Every Steps", 0,
            "Write a restart checkpoint every N steps and at the end (0: none; SIGINT/SIGTERM always write one)",
            intRange(0, 2000000000));
    out.set("Checkpoint File", "checkpoint.h5",
            "Checkpoint file, relative to the output folder; each replaces the previous one atomically "
            "(continue with plunge run SCENE --restart FILE)");
    ParameterList& cav = out.sublist("Cavity", false,
                                     "cavity.csv: the air cavity a body opens below the free surface (core/Cavity.hpp)");
    cav.set("Every Steps", 0, "Measure the cavity every N steps and at step 0 (0: not at all)", intRange(0, 2000000000));
    cav.set("Surface Level", 0.0, "Vertical coordinate of the undisturbed free surface [m]");
    cav.set("Lower Corner", Array<double>(), "Analysis window, normally the tank's inside [m] (empty: the Domain)");
    cav.set("Upper Corner", Array<double>(), "Analysis window's upper corner [m] (empty: the Domain); air reaching "
                                             "its top face is the atmosphere");
    cav.set("Cell Size", 0.5, "Cell size of the analysis grid, in particle spacings", atLeast(0.05));
    cav.set("Wet Radius", 1.0,
            "A cell is wet (or solid) when a fluid (or wall/body) particle is within this many particle spacings "
            "of its centre; about 1 closes the gaps between neighbours",
            atLeast(0.1));
    cav.set("Body", 0, "Index of the body (block order) whose cavity is measured", intRange(0, 1000000));

    s->set("Linear Solver", *linearSolverValidParameters(),
           "Belos solver + Ifpack2/MueLu preconditioner of the PPE; include a preset from parameter-lists/");
    return RCP<const ParameterList>(s);
  }();
  return valid;
}

namespace {

void checkLength(const ParameterList& list, const std::string& name, int dim, const std::string& where,
                 const std::string& source) {
  const auto& a = list.get<Array<double>>(name);
  if (static_cast<int>(a.size()) != dim)
    throw InputError(source + ": parameter '" + where + name + "' has " + std::to_string(a.size()) +
                     " entries; Domain/Dimension is " + std::to_string(dim) + ", so it needs " +
                     std::to_string(dim));
}

void validateScene(ParameterList& p, const std::string& source) {
  validateAndFillDefaults(p, *sceneValidParameters(), source);
  const int dim = p.sublist("Domain").get<int>("Dimension");
  checkLength(p.sublist("Domain"), "Lower Corner", dim, "Domain/", source);
  checkLength(p.sublist("Domain"), "Upper Corner", dim, "Domain/", source);
  checkLength(p.sublist("Fluid"), "Gravity", dim, "Fluid/", source);
  ParameterList& blocks = p.sublist("Geometry").sublist("Blocks");
  for (auto it = blocks.begin(); it != blocks.end(); ++it) {
    const std::string name = blocks.name(it);
    const std::string where = "Geometry/Blocks/" + name + "/";
    if (!blocks.isSublist(name))
      throw InputError(source + ": 'Geometry/Blocks/" + name + "' must be a sublist (one block)");
    ParameterList& b = blocks.sublist(name);
    validateAndFillDefaults(b, *blockValidParameters(dim), source + ": block '" + name + "'");
    for (const char* v : {"Lower Corner", "Upper Corner", "Centre", "Semi-Axes", "Initial Velocity",
                          "Initial Strain Rate"})
      checkLength(b, v, dim, where, source);
    checkLength(b, "Initial Angular Velocity", dim == 2 ? 1 : 3, where, source);
    checkLength(b, "Orientation", dim == 2 ? 1 : 4, where, source);
    if (b.get<Array<double>>("Probes").size() % dim != 0)
      throw InputError(source + ": parameter '" + where + "Probes' has " +
                       std::to_string(b.get<Array<double>>("Probes").size()) + " entries: it needs " +
                       std::to_string(dim) + " per probe (Domain/Dimension is " + std::to_string(dim) + ")");
  }
  for (const auto& m : splitModuleList(p.sublist("Physics").get<std::string>("Modules"))) {
    const auto names = moduleNames();
    if (std::find(names.begin(), names.end(), m) == names.end()) {
      std::string allowed;
      for (const auto& n : names) allowed += (allowed.empty() ? "" : ", ") + n;
      throw InputError(source + ": parameter 'Physics/Modules' names an unknown module '" + m +
                       "'. Allowed: " + allowed);
    }
  }
  const auto allowedFields = snapshotFieldNames();
  for (const auto& f : splitFieldList(p.sublist("Output").get<std::string>("Fields")))
    if (std::find(allowedFields.begin(), allowedFields.end(), f) == allowedFields.end())
      throw InputError(source + ": parameter 'Output/Fields' names an unknown field '" + f +
                       "'. Allowed: position, velocity, pressure, density, kind, body, id");
  checkLinearSolverNames(p.sublist("Linear Solver"), source);
  const std::string lattice = p.sublist("Geometry").get<std::string>("Lattice");
  if (lattice != "Square") {
    const int latticeDim = lattice == "Hexagonal" ? 2 : 3;
    if (dim != latticeDim)
      throw InputError(source + ": 'Geometry/Lattice' = " + lattice + " is implemented in " +
                       std::to_string(latticeDim) + "D only (Domain/Dimension is " + std::to_string(dim) +
                       "); use Square or " + (dim == 2 ? "Hexagonal" : "Face Centred Cubic"));
    const std::string periodic = p.sublist("Domain").get<std::string>("Periodic");
    if (!periodic.empty() && lattice == "Hexagonal")
      throw InputError(source + ": 'Geometry/Lattice' = Hexagonal with 'Domain/Periodic' axes is not supported "
                       "(a period would need a whole number of hexagonal columns and rows); use Square");
    if (!periodic.empty()) {
      // The 3D lattices are fitted to the first fluid box, with an even number of
      // steps along a periodic axis, so that box must span the period.
      const ParameterList* fluid = latticeFitBox(p);
      const auto& lo = p.sublist("Domain").get<Array<double>>("Lower Corner");
      const auto& hi = p.sublist("Domain").get<Array<double>>("Upper Corner");
      std::stringstream axes(periodic);
      for (std::string a; axes >> a;) {
        const int d = a[0] - 'x';
        if (a.size() != 1 || d < 0 || d >= dim) continue;  // an unknown axis is refused where the domain is read
        const bool spans = fluid && std::abs(fluid->get<Array<double>>("Lower Corner")[d] - lo[d]) < 1e-9 * (hi[d] - lo[d]) &&
                           std::abs(fluid->get<Array<double>>("Upper Corner")[d] - hi[d]) < 1e-9 * (hi[d] - lo[d]);
        if (!spans)
          throw InputError(source + ": 'Geometry/Lattice' = " + lattice + " with 'Domain/Periodic' axis " + a +
                           ": the first fluid box must span the domain along it (the lattice is fitted to that "
                           "box with an even number of steps per period)");
      }
    }
  }
  // Extrapolated wall rows make the PPE matrix non-symmetric: CG breaks down on it.
  const auto& solver = p.sublist("Linear Solver");
  if (p.sublist("Pressure").get<std::string>("Wall Pressure") == "Extrapolated" && solver.isParameter("Solver Type") &&
      solver.get<std::string>("Solver Type") == "CG")
    throw InputError(source + ": 'Pressure/Wall Pressure' = Extrapolated gives a non-symmetric pressure matrix, "
                     "which 'Linear Solver/Solver Type' = CG cannot solve: use BiCGStab or GMRES (e.g. "
                     "--set \"Linear Solver/Include=bicgstab-ilut.xml\")");
}
}  // namespace

namespace {
// "--set Sublist/Include=FILE" swaps a whole sublist for a file (e.g. a solver preset): the
// file's entries replace the sublist's. Looked up as given, next to the scene, then in
// parameter-lists/.
bool applyIncludeOverride(ParameterList& scene, const std::string& scenePath, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos) return false;
  std::string lhs = assignment.substr(0, eq), file = assignment.substr(eq + 1);
  const std::string suffix = "Include";
  if (lhs.size() < suffix.size() || lhs.compare(lhs.size() - suffix.size(), suffix.size(), suffix) != 0)
    return false;
  lhs.erase(lhs.size() - suffix.size());
  ParameterList* target = &scene;
  std::stringstream names(lhs);
  for (std::string name; std::getline(names, name, '/');)
    if (!name.empty()) target = &target->sublist(name);
  namespace fs = std::filesystem;
  const std::vector<fs::path> candidates = {fs::path(file), fs::path(scenePath).parent_path() / file,
                                            fs::path(parameterListsDirectory()) / file};
  for (const auto& c : candidates) {
    if (!fs::is_regular_file(c)) continue;
    const auto included = readParameterFile(c.string(), {parameterListsDirectory()});
    for (auto it = included->begin(); it != included->end(); ++it) {
      target->remove(included->name(it), false);
      target->setEntry(included->name(it), included->entry(it));
    }
    return true;
  }
  std::string searched;
  for (const auto& c : candidates) searched += (searched.empty() ? "" : ", ") + c.lexically_normal().string();
  throw InputError("override '" + assignment + "': include file not found; searched: " + searched);
}
}  // namespace

SceneInput loadScene(const std::string& path, const std::vector<std::string>& overrides) {
  SceneInput in;
  in.path = path;
  in.params = readParameterFile(path, {parameterListsDirectory()});
  for (const auto& o : overrides)
    if (!applyIncludeOverride(*in.params, path, o)) applyOverride(*in.params, *sceneValidParameters(), o);
  validateScene(*in.params, path);
  in.dimension = in.params->sublist("Domain").get<int>("Dimension");
  return in;
}

RCP<ParameterList> loadSublistFile(const std::string& path, const std::vector<std::string>& overrides) {
  RCP<ParameterList> list = readParameterFile(path, {parameterListsDirectory()});
  const std::string name = list->name();
  const ParameterList& scene = *sceneValidParameters();
  if (!scene.isSublist(name)) {
    std::string allowed;
    for (auto it = scene.begin(); it != scene.end(); ++it)
      if (scene.isSublist(scene.name(it))) allowed += (allowed.empty() ? "" : ", ") + scene.name(it);
    throw InputError(path + ": root list '" + name + "' is neither a scene (it has no 'Domain' sublist) "
                     "nor a reusable sublist. Allowed sublist names: " + allowed);
  }
  for (const auto& o : overrides) applyOverride(*list, scene.sublist(name), o);
  validateAndFillDefaults(*list, scene.sublist(name), path);
  if (name == "Linear Solver") checkLinearSolverNames(*list, path);
  return list;
}

}  // namespace plunge
