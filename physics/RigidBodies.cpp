#include "physics/RigidBodies.hpp"

#include "physics/SceneValues.hpp"

#include <Teuchos_Array.hpp>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace plunge {

using Teuchos::Array;
using Teuchos::ParameterList;

namespace {
Vec3 add(const Vec3& a, const Vec3& b, double s = 1.0) { return {a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]}; }
Vec3 sub(const Vec3& a, const Vec3& b) { return add(a, b, -1.0); }

// "x rotation" -> held velocity components (x y z, rotation about x y z); "rotation" holds every
// rotation, rx/ry/rz one axis (3D).
template <int Dim>
std::array<bool, 6> parseFixed(const std::string& text) {
  std::array<bool, 6> f{};
  std::stringstream ss(text);
  for (std::string w; ss >> w;) {
    if (w == "x") f[0] = true;
    else if (w == "y") f[1] = true;
    else if (Dim == 3 && w == "z") f[2] = true;
    else if (w == "rotation") f[3] = f[4] = f[5] = true;
    else if (Dim == 3 && (w == "rx" || w == "ry" || w == "rz")) f[3 + (w[1] - 'x')] = true;
    else
      throw std::invalid_argument("Fixed Degrees Of Freedom: unknown word '" + w + "'; allowed: x y " +
                                  std::string(Dim == 3 ? "z rx ry rz " : "") + "rotation");
  }
  return f;
}

// The surface point of `shape` furthest along the unit direction d (its frame): where the body
// first meets a level surface when it falls along d.
template <int Dim>
Vec<Dim> supportPoint(const Shape<Dim>& shape, const Vec<Dim>& d) {
  Vec<Dim> s{};
  if (shape.type == ShapeType::Box) {
    for (int k = 0; k < Dim; ++k) s[k] = std::abs(d[k]) > 1e-9 ? std::copysign(shape.half[k], d[k]) : 0.0;
    return s;
  }
  double n = 0.0;
  for (int k = 0; k < Dim; ++k) n += std::pow(shape.half[k] * d[k], 2);
  n = std::sqrt(n);
  for (int k = 0; k < Dim; ++k) s[k] = shape.half[k] * shape.half[k] * d[k] / n;
  return s;
}
}  // namespace

bool passiveBodyCoupling(const ParameterList& scene) {
  return scene.sublist("Rigid Bodies").get<std::string>("Pressure Coupling") == "Passive Fluid";
}

template <int Dim>
std::vector<BodySpec<Dim>> bodySpecs(const ParameterList& scene) {
  std::vector<BodySpec<Dim>> specs;
  const auto& blocks = scene.sublist("Geometry").sublist("Blocks");
  const Vec<Dim> g = vecOf<Dim>(scene.sublist("Fluid"), "Gravity");
  for (auto it = blocks.begin(); it != blocks.end(); ++it) {
    const std::string name = blocks.name(it);
    const auto& b = blocks.sublist(name);
    if (b.get<std::string>("Kind") != "Body") continue;
    try {
      BodySpec<Dim> s;
      s.name = name;
      if (b.get<std::string>("Shape") == "Box") {
        s.shape.type = ShapeType::Box;
        const Vec<Dim> lo = vecOf<Dim>(b, "Lower Corner"), hi = vecOf<Dim>(b, "Upper Corner");
        for (int d = 0; d < Dim; ++d) {
          if (!(hi[d] > lo[d])) throw std::invalid_argument("box has Upper Corner <= Lower Corner on some axis");
          s.shape.half[d] = 0.5 * (hi[d] - lo[d]);
          s.centre[d] = 0.5 * (hi[d] + lo[d]);
        }
      } else {
        s.shape.type = ShapeType::Ellipsoid;
        s.shape.half = vecOf<Dim>(b, "Semi-Axes");
        s.centre = vecOf<Dim>(b, "Centre");
        for (int d = 0; d < Dim; ++d)
          if (!(s.shape.half[d] > 0.0)) throw std::invalid_argument("Semi-Axes must be positive");
      }
      const auto& o = b.get<Array<double>>("Orientation");
      const double deg = M_PI / 180.0;
      s.orientation = Dim == 2 ? Quaternion::axisAngle({0, 0, 1}, o[0] * deg)
                               : Quaternion::axisAngle({o[0], o[1], o[2]}, o[3] * deg);
      if (Dim == 3 && o[0] == 0 && o[1] == 0 && o[2] == 0)
        throw std::invalid_argument("Orientation: the rotation axis {x, y, z} must not be zero");
      s.density = b.get<double>("Density");
      s.viscosityFactor = b.get<double>("Viscosity Factor");
      s.motion = b.get<std::string>("Motion") == "Prescribed" ? BodyMotion::Prescribed : BodyMotion::Free;
      s.settlesWithPool = b.get<std::string>("Settling") == "Free";
      s.fixed = parseFixed<Dim>(b.get<std::string>("Fixed Degrees Of Freedom"));
      s.layout = bodyLayoutFromName(b.get<std::string>("Layout"));
      s.conformingLayers = b.get<int>("Conforming Layers");
      s.velocity = to3<Dim>(vecOf<Dim>(b, "Initial Velocity"));
      s.equivalentSpeed = b.get<double>("Equivalent Entry Speed");
      const auto& w = b.get<Array<double>>("Initial Angular Velocity");
      s.angularVelocity = Dim == 2 ? Vec3{0, 0, w[0]} : Vec3{w[0], w[1], w[2]};
      // The first probe: the lowest surface point (along gravity, or -y without it) at the start.
      Vec3 down{0, Dim == 2 ? -1.0 : 0.0, Dim == 3 ? -1.0 : 0.0};
      const double gn = std::sqrt(dot<Dim>(g, g));
      if (gn > 0)
        for (int d = 0; d < Dim; ++d) down[d] = g[d] / gn;
      s.probes.push_back(supportPoint<Dim>(s.shape, from3<Dim>(transpose(s.orientation.matrix()) * down)));
      const auto& p = b.get<Array<double>>("Probes");
      for (long k = 0; k + Dim <= static_cast<long>(p.size()); k += Dim) {
        Vec<Dim> q;
        for (int d = 0; d < Dim; ++d) q[d] = p[k + d];
        s.probes.push_back(q);
      }
      specs.push_back(s);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("Geometry/Blocks/" + name + ": " + e.what());
    }
  }
  return specs;
}

template <int Dim>
double BodySpec<Dim>::signedDistance(const Vec<Dim>& x) const {
  Vec3 r{};
  for (int d = 0; d < Dim; ++d) r[d] = x[d] - centre[d];
  return shape.signedDistance(from3<Dim>(transpose(orientation.matrix()) * r));
}

template <int Dim>
Mat3 RigidBody<Dim>::inertiaWorld() const {
  const Mat3 R = rotation();
  return R * inertia * transpose(R);
}

template <int Dim>
Vec3 RigidBody<Dim>::velocityAt(const Vec3& x) const {
  return add(V, cross(Omega, sub(x, X)));
}

template <int Dim>
Vec3 RigidBody<Dim>::shapeFrame(const double* x) const {
  Vec3 r{};
  for (int d = 0; d < Dim; ++d) r[d] = x[d] - X[d];
  return add(transpose(rotation()) * r, shapeFromCom);
}

template <int Dim>
double RigidBody<Dim>::signedDistance(const double* x) const {
  return spec.shape.signedDistance(from3<Dim>(shapeFrame(x)));
}

template <int Dim>
double RigidBody<Dim>::reach() const {
  return spec.shape.boundingRadius() + std::sqrt(dot<3>(shapeFromCom, shapeFromCom));
}

template <int Dim>
Vec3 RigidBody<Dim>::worldPoint(const Vec<Dim>& shapePoint) const {
  return add(X, rotation() * sub(to3<Dim>(shapePoint), shapeFromCom));
}

template <int Dim>
double RigidBody<Dim>::translationalEnergy() const {
  return 0.5 * mass * dot<3>(V, V);
}

template <int Dim>
double RigidBody<Dim>::rotationalEnergy() const {
  return 0.5 * dot<3>(Omega, inertiaWorld() * Omega);
}

template <int Dim>
std::string describe(const RigidBody<Dim>& b) {
  const double rho = b.spec.density, exactMass = rho * b.spec.shape.measure();
  const auto J = b.spec.shape.secondMoments();
  std::ostringstream s;
  s << "body '" << b.spec.name << "': " << b.local.size() << " particles ("
    << (b.spec.layout == BodyLayout::Lattice ? "Lattice" : "Conforming") << "), mass " << b.mass << " kg"
    << (Dim == 2 ? "/m" : "") << " (shape " << exactMass << ", " << std::showpos << 100.0 * (b.mass / exactMass - 1.0)
    << std::noshowpos << " %), centre of mass " << std::sqrt(dot<3>(b.shapeFromCom, b.shapeFromCom))
    << " m from the shape's centre";
  // Exact inertia about the shape's centre: I_ii = rho (sum of the other two J).
  for (int i = Dim == 2 ? 2 : 0; i < 3; ++i) {
    double exact = 0.0;
    for (int k = 0; k < Dim; ++k)
      if (k != i) exact += rho * J[k][k];
    s << ", I_" << "xyz"[i] << "xyz"[i] << " " << b.inertia[i][i] << " (shape " << exact << ", " << std::showpos
      << 100.0 * (b.inertia[i][i] / exact - 1.0) << std::noshowpos << " %)";
  }
  if (b.spec.equivalentSpeed > 0.0)
    s << "; entry speed " << std::sqrt(dot<3>(b.spec.velocity, b.spec.velocity)) << " m/s (kinetic energy of "
      << b.spec.equivalentSpeed << " m/s without spin)";
  return s.str();
}

template <int Dim>
double RigidBody<Dim>::potentialEnergy(const Vec<Dim>& g) const {
  return -mass * dot<Dim>(g, from3<Dim>(X));
}

template <int Dim>
RigidBodies<Dim>::RigidBodies(std::vector<BodySpec<Dim>> specs, const ParticleSet<Dim>& ps, double dx,
                              const Vec<Dim>& gravity, const Communicator* ranks)
    : ranks_(ranks), contactDistance_(dx), gravity_(gravity) {
  bodies_.resize(specs.size());
  index(ps);
  for (std::size_t i = 0; i < specs.size(); ++i) {
    RigidBody<Dim>& b = bodies_[i];
    b.spec = specs[i];
    const auto& m = members_[i];
    if (m.empty()) throw std::invalid_argument("Geometry/Blocks/" + b.spec.name + ": the body has no particles");
    b.firstGid = ps.gid(m.front());
    for (std::size_t j = 0; j < m.size(); ++j)
      if (ps.gid(m[j]) != b.firstGid + static_cast<GlobalId>(j))
        throw std::logic_error("RigidBodies: the particles of body '" + b.spec.name + "' have no consecutive global ids");
    // Centre of mass and inertia of the particles, each a cell of its volume (uniform density):
    // I = sum m (|r|^2 1 - r r^T) + the cells' own m V^(2/Dim) / 6 (exact for full square cells).
    double volume = 0.0;
    Vec3 com{};
    for (std::size_t k : m) {
      volume += ps.volume(k);
      for (int d = 0; d < Dim; ++d) com[d] += ps.volume(k) * ps.x(k, d);
    }
    for (int d = 0; d < Dim; ++d) com[d] /= volume;
    b.mass = b.spec.density * volume;
    b.X = com;
    b.q = b.spec.orientation;
    b.V = b.spec.velocity;
    b.Omega = b.spec.angularVelocity;
    const Mat3 Rt = transpose(b.rotation());
    for (std::size_t k : m) {
      Vec3 r{};
      for (int d = 0; d < Dim; ++d) r[d] = ps.x(k, d) - com[d];
      const Vec3 l = Rt * r;
      b.local.push_back(l);
      const double m = b.spec.density * ps.volume(k), own = m * std::pow(ps.volume(k), 2.0 / Dim) / 6.0;
      for (int i2 = 0; i2 < 3; ++i2)
        for (int j = 0; j < 3; ++j)
          if (Dim == 3 || (i2 == 2 && j == 2))
            b.inertia[i2][j] += m * ((i2 == j ? dot<3>(l, l) : 0.0) - l[i2] * l[j]) + (i2 == j ? own : 0.0);
    }
    Vec3 c{};
    for (int d = 0; d < Dim; ++d) c[d] = com[d] - b.spec.centre[d];
    b.shapeFromCom = Rt * c;
    b.probePressure.assign(b.spec.probes.size(), 0.0);
    if (b.spec.equivalentSpeed > 0.0) {
      // 1/2 M V^2 + 1/2 w.I w = 1/2 M U^2, V along the Initial Velocity.
      const double energy = 0.5 * b.mass * b.spec.equivalentSpeed * b.spec.equivalentSpeed;
      const double spin = b.rotationalEnergy(), speed = std::sqrt(dot<3>(b.spec.velocity, b.spec.velocity));
      if (spin >= energy || speed == 0.0)
        throw std::invalid_argument("Geometry/Blocks/" + b.spec.name + ": Equivalent Entry Speed " +
                                    std::to_string(b.spec.equivalentSpeed) + " m/s: " +
                                    (speed == 0.0 ? "the Initial Velocity gives no direction"
                                                  : "the spin alone has more kinetic energy"));
      const double scale = std::sqrt(2.0 * (energy - spin) / b.mass) / speed;
      for (int d = 0; d < 3; ++d) b.spec.velocity[d] *= scale;
      b.V = b.spec.velocity;
    }
  }
}

template <int Dim>
void RigidBodies<Dim>::index(const ParticleSet<Dim>& ps) {
  members_.assign(bodies_.size(), {});
  ownedMembers_.assign(bodies_.size(), 0);
  for (std::size_t k = 0; k < ps.size(); ++k) {
    if (ps.kindOf(k) != ParticleKind::Body) continue;
    const int i = ps.body(k);
    if (i < 0 || i >= static_cast<int>(bodies_.size()))
      throw std::logic_error("RigidBodies: particle " + std::to_string(k) + " belongs to no body of the scene");
    members_[i].push_back(k);
    if (k < ps.nOwned) ++ownedMembers_[i];
  }
}

template <int Dim>
Vec<Dim> RigidBodies<Dim>::shapeFramePosition(std::size_t k, const ParticleSet<Dim>& ps) const {
  const auto& b = bodies_[ps.body(k)];
  return from3<Dim>(add(b.offset(ps, k), b.shapeFromCom));
}

template <int Dim>
double RigidBodies<Dim>::viscosityFactor(const ParticleSet<Dim>& ps, int b) const {
  return ps.kindOf(b) == ParticleKind::Body ? bodies_[ps.body(b)].spec.viscosityFactor : 1.0;
}

template <int Dim>
void RigidBodies<Dim>::place(ParticleSet<Dim>& ps, std::size_t i, const RigidBody<Dim>& b,
                             const VectorView<Dim>* v0) const {
  // Every copy, ghosts too: each rank places them from the same state.
  const Mat3 R = b.rotation();
  for (std::size_t k : members_[i]) {
    const Vec3 r = R * b.offset(ps, k);
    const Vec3 u = add(b.V, cross(b.Omega, r));
    for (int d = 0; d < Dim; ++d) {
      ps.x(k, d) = b.X[d] + r[d];
      ps.v(k, d) = u[d];
      if (v0) (*v0)(k, d) = u[d];
    }
  }
}

// Added moment of inertia (about z) of the water around a body in 2D potential flow: an ellipse of
// semi-axes a, b has pi/8 rho (a^2 - b^2)^2 per metre (zero for a circle); a box takes the ellipse
// of its half sizes (an estimate). 3D: zero for a sphere, else the body's own Izz scaled by the
// density ratio (a conservative estimate until 3D shapes are measured).
template <int Dim>
double RigidBodies<Dim>::rotationalAddedInertia(const RigidBody<Dim>& b) const {
  const auto& h = b.spec.shape.half;
  if constexpr (Dim == 2) {
    return M_PI / 8.0 * fluidDensity_ * std::pow(h[0] * h[0] - h[1] * h[1], 2);
  } else {
    const bool sphere = b.spec.shape.type == ShapeType::Ellipsoid && h[0] == h[1] && h[1] == h[2];
    return sphere ? 0.0 : fluidDensity_ / b.spec.density * b.inertia[2][2];
  }
}

template <int Dim>
void RigidBodies<Dim>::predict(ParticleSet<Dim>& ps, VectorView<Dim> v0, double dt, bool settling) {
  saved_ = bodies_;
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    auto& b = bodies_[i];
    if (held(b, settling)) {
      // Settling: the body is a fixed solid; its state waits for t = 0.
      RigidBody<Dim> still = b;
      still.V = still.Omega = Vec3{};
      place(ps, i, still, &v0);
      continue;
    }
    b.X = add(b.X, b.V, dt);
    b.q = (Quaternion::rotationVector({dt * b.Omega[0], dt * b.Omega[1], dt * b.Omega[2]}) * b.q).normalised();
    place(ps, i, b, &v0);
  }
}

template <int Dim>
void RigidBodies<Dim>::predictVelocity(ParticleSet<Dim>& ps, const Vec<Dim>& bodyAcceleration, double dt,
                                       bool settling) const {
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    if (held(bodies_[i], settling)) continue;
    for (std::size_t k : members_[i])
      for (int d = 0; d < Dim; ++d) ps.v(k, d) += dt * bodyAcceleration[d];
  }
}

template <int Dim>
void RigidBodies<Dim>::sumLoads(const ParticleSet<Dim>& ps, const VectorView<Dim>& solidForce) {
  // The modules write the fluid's force on the owned body particles (their neighbourhoods are
  // whole): each rank sums its owned ones.
  std::vector<double> loads(6 * bodies_.size(), 0.0);
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const auto& b = bodies_[i];
    Vec3 force{}, torque{};
    for (std::size_t j = 0; j < ownedMembers_[i]; ++j) {
      const std::size_t k = members_[i][j];
      Vec3 f{}, r{};
      for (int d = 0; d < Dim; ++d) {
        f[d] = solidForce(k, d);
        r[d] = ps.x(k, d) - b.X[d];
      }
      force = add(force, f);
      torque = add(torque, cross(r, f));
    }
    std::copy(force.begin(), force.end(), &loads[6 * i]);
    std::copy(torque.begin(), torque.end(), &loads[6 * i + 3]);
  }
  sumOverRanks(loads.data(), loads.size());
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    std::copy(&loads[6 * i], &loads[6 * i + 3], bodies_[i].force.begin());
    std::copy(&loads[6 * i + 3], &loads[6 * i + 6], bodies_[i].torque.begin());
  }
}

template <int Dim>
void RigidBodies<Dim>::advance(RigidBody<Dim>& b, const Vec3& accel, const Vec3& angularAccel, double dt) const {
  // Held components (Fixed Degrees Of Freedom) and prescribed bodies keep their velocity.
  if (b.spec.motion == BodyMotion::Prescribed) return;
  for (int d = 0; d < 3; ++d) {
    if (!b.spec.fixed[d]) b.V[d] += dt * accel[d];
    if (!b.spec.fixed[3 + d]) b.Omega[d] += dt * angularAccel[d];
  }
}

template <int Dim>
void RigidBodies<Dim>::correct(ParticleSet<Dim>& ps, const Neighbourhood<Dim>& nb, const VectorView<Dim>& solidForce,
                               const Vec<Dim>& bodyAcceleration, double dt, bool settling) {
  sumLoads(ps, solidForce);  // pressure + viscous, at the predicted pose
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    auto& b = bodies_[i];
    const auto& n = saved_[i];
    const Mat3 I = b.inertiaWorld(), Iinv = inverseInertia(I);
    // Added-mass stabilisation of the fluid's part of the acceleration, F / M and I^-1 tau:
    // (M + m~) A^{n+1} = F + m~ A^n with m~ = c max(0, rho_fluid V - M), c times the mass of water
    // the body displaces beyond its own; the rotation likewise with the added moment of inertia of
    // its shape (rotationalAddedInertia: none for a circle, whose pressure has no torque, so its spin
    // is not filtered: the filter's lag made a floating cylinder's roll grow at ~1/s). The fluid's force lags the body's
    // acceleration by a step (it reacts to the velocity the PPE saw), so the explicit update A = F/M
    // alternates and grows once the added mass m_a exceeds M; with m~ >= m_a / 2 it is damped, with
    // m~ = m_a it gives the coupled acceleration at once, and a steady force is unchanged, as is
    // gravity (free flight stays exact). The body's momentum then differs from the impulse the
    // fluid gave by m~ dt (A^N - A^0): bounded, not a drift. Held bodies keep the filter running,
    // so that a release starts from the settled force.
    const double k = addedMassFactor_ * std::max(0.0, fluidDensity_ / b.spec.density - 1.0);  // m~ / M
    const double kRot = addedMassFactor_ * std::max(0.0, rotationalAddedInertia(b) / b.inertia[2][2] - 1.0);
    const Vec3 phi = Iinv * b.torque;
    for (int d = 0; d < 3; ++d) {
      b.A[d] = (b.force[d] / b.mass + k * n.A[d]) / (1.0 + k);
      b.Alpha[d] = (phi[d] + kRot * n.Alpha[d]) / (1.0 + kRot);
    }
    if (held(b, settling)) continue;
    const Vec3 a = add(to3<Dim>(bodyAcceleration), b.A);
    const Vec3 alpha = sub(b.Alpha, Iinv * cross(n.Omega, I * n.Omega));
    advance(b, a, alpha, dt);  // from V^n, Omega^n: predict() moved only the pose
  }
  contact(ps, nb, settling);
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    auto& b = bodies_[i];
    const auto& n = saved_[i];
    if (held(b, settling)) continue;
    for (int d = 0; d < 3; ++d) b.X[d] = n.X[d] + 0.5 * dt * (n.V[d] + b.V[d]);
    const Vec3 turn = {0.5 * dt * (n.Omega[0] + b.Omega[0]), 0.5 * dt * (n.Omega[1] + b.Omega[1]),
                       0.5 * dt * (n.Omega[2] + b.Omega[2])};
    b.q = (Quaternion::rotationVector(turn) * n.q).normalised();
    place(ps, i, b, nullptr);
  }
}

template <int Dim>
void RigidBodies<Dim>::contact(const ParticleSet<Dim>& ps, const Neighbourhood<Dim>& nb, bool settling) {
  // The contact patch of body i with solid o (o = 0 the walls, else body o - 1): the sums over its
  // owned particles' contacts of w n, w x and w (w = d0 - r), then over the ranks. They depend on
  // the positions only, so every patch is found before any impulse changes a velocity.
  const std::size_t nBodies = bodies_.size(), solids = nBodies + 1, kPatch = 7;
  std::vector<double> patches(nBodies * solids * kPatch, 0.0);
  const double d0 = contactDistance_;
  auto moves = [&](const RigidBody<Dim>& b) { return b.spec.motion != BodyMotion::Prescribed && !held(b, settling); };
  for (std::size_t i = 0; i < nBodies; ++i) {
    if (!moves(bodies_[i])) continue;
    for (std::size_t j = 0; j < ownedMembers_[i]; ++j) {
      const std::size_t k = members_[i][j];
      nb.forEachNeighbour(k, [&](int c, const Vec<Dim>& rkc, double r, const Vec<Dim>&) {
        const ParticleKind kc = ps.kindOf(c);
        if (r >= d0 || r <= 0.0 || kc == ParticleKind::Fluid) return;
        const int other = kc == ParticleKind::Wall ? -1 : ps.body(c);
        if (other == static_cast<int>(i)) return;
        double* p = &patches[(i * solids + other + 1) * kPatch];
        const double w = d0 - r;
        for (int d = 0; d < Dim; ++d) {
          p[d] += w * rkc[d] / r;  // from the other solid towards this body
          p[3 + d] += w * ps.x(k, d);
        }
        p[6] += w;
      });
    }
  }
  sumOverRanks(patches.data(), patches.size());
  for (std::size_t i = 0; i < nBodies; ++i) {
    auto& b = bodies_[i];
    if (!moves(b)) continue;
    for (std::size_t s = 0; s < solids; ++s) {
      const double* p = &patches[(i * solids + s) * kPatch];
      const int other = static_cast<int>(s) - 1;
      const double len = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
      if (p[6] == 0.0 || len == 0.0) continue;
      const Vec3 n = {p[0] / len, p[1] / len, p[2] / len};
      const Vec3 x = {p[3] / p[6], p[4] / p[6], p[5] / p[6]};
      RigidBody<Dim>* o = other >= 0 && bodies_[other].spec.motion == BodyMotion::Free && !held(bodies_[other], settling)
                              ? &bodies_[other]
                              : nullptr;
      Vec3 vrel = b.velocityAt(x);
      if (other >= 0) vrel = sub(vrel, bodies_[other].velocityAt(x));
      const double vn = dot<3>(vrel, n);
      if (vn >= 0.0) continue;  // separating
      // Impulse J n at x: J = -(1 + e) v_n / (1/M + (r x n) . I^-1 (r x n) [+ the other body's]).
      auto invMass = [&](const RigidBody<Dim>& body) {
        const Vec3 rn = cross(sub(x, body.X), n);
        return 1.0 / body.mass + dot<3>(rn, inverseInertia(body.inertiaWorld()) * rn);
      };
      const double J = -(1.0 + restitution_) * vn / (invMass(b) + (o ? invMass(*o) : 0.0));
      auto kick = [&](RigidBody<Dim>& body, double sign) {
        const Vec3 impulse = {sign * J * n[0], sign * J * n[1], sign * J * n[2]};
        const Vec3 dw = inverseInertia(body.inertiaWorld()) * cross(sub(x, body.X), impulse);
        for (int d = 0; d < 3; ++d) {
          if (!body.spec.fixed[d]) body.V[d] += impulse[d] / body.mass;
          if (!body.spec.fixed[3 + d]) body.Omega[d] += dw[d];
        }
      };
      kick(b, 1.0);
      if (o) kick(*o, -1.0);
    }
  }
}

template <int Dim>
void RigidBodies<Dim>::startSettling() {
  for (auto& b : bodies_)
    if (b.spec.settlesWithPool) b.V = b.Omega = Vec3{};
}

template <int Dim>
void RigidBodies<Dim>::settle(ParticleSet<Dim>& ps, double factor, bool atRest) {
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    auto& b = bodies_[i];
    if (!b.spec.settlesWithPool) continue;
    for (int d = 0; d < 3; ++d) {
      b.V[d] = atRest ? b.spec.velocity[d] : factor * b.V[d];
      b.Omega[d] = atRest ? b.spec.angularVelocity[d] : factor * b.Omega[d];
    }
    place(ps, i, b, nullptr);
  }
}

template <int Dim>
void RigidBodies<Dim>::restore(ParticleSet<Dim>& ps) {
  if (saved_.size() != bodies_.size()) return;
  bodies_ = saved_;
  place(ps);
}

template <int Dim>
void RigidBodies<Dim>::keepFluidOutside(ParticleSet<Dim>& ps) const {
  for (const auto& b : bodies_) {
    const double reach = b.reach();
    const Mat3 R = b.rotation();
#pragma omp parallel for schedule(static)
    for (std::size_t a = 0; a < ps.nOwned; ++a) {
      if (ps.kindOf(a) != ParticleKind::Fluid) continue;
      Vec3 r{};
      for (int d = 0; d < Dim; ++d) r[d] = ps.x(a, d) - b.X[d];
      if (dot<3>(r, r) > reach * reach) continue;
      const Vec3 local = b.shapeFrame(&ps.x(a, 0));
      const double sd = b.spec.shape.signedDistance(from3<Dim>(local));
      if (sd >= 0.0) continue;
      const Vec3 n = R * to3<Dim>(b.spec.shape.outwardNormal(from3<Dim>(local)));
      Vec3 x{}, u{};
      for (int d = 0; d < Dim; ++d) {
        ps.x(a, d) -= sd * n[d];
        x[d] = ps.x(a, d);
        u[d] = ps.v(a, d);
      }
      const double un = dot<3>(sub(u, b.velocityAt(x)), n);
      if (un < 0.0)
        for (int d = 0; d < Dim; ++d) ps.v(a, d) -= un * n[d];
    }
  }
}

template <int Dim>
void RigidBodies<Dim>::checkNoFluidInside(const ParticleSet<Dim>& ps) const {
  const double dx = contactDistance_;
  for (const auto& b : bodies_) {
    const double reach = b.reach() + dx;
    for (std::size_t a = 0; a < ps.nOwned; ++a) {
      if (ps.kindOf(a) != ParticleKind::Fluid) continue;
      double r2 = 0.0;
      for (int d = 0; d < Dim; ++d) r2 += std::pow(ps.x(a, d) - b.X[d], 2);
      if (r2 > reach * reach) continue;
      const double sd = b.signedDistance(&ps.x(a, 0));
      if (sd >= -0.5 * dx) continue;
      std::ostringstream msg;
      msg << "fluid particle " << a << " (global id " << ps.gid(a) << ") at (";
      for (int e = 0; e < Dim; ++e) msg << (e ? ", " : "") << ps.x(a, e);
      msg << ") is " << -sd << " m inside the body '" << b.spec.name << "' (it crossed the body's surface layer)";
      throw std::runtime_error(msg.str());
    }
  }
}

template <int Dim>
void RigidBodies<Dim>::measureProbes(const ParticleSet<Dim>& ps, const Kernel<Dim>& kernel) {
  // Per probe the sums of V W and V W p over this rank's owned fluid, then over the ranks.
  const double R = kernel.supportRadius();
  std::vector<double> sums;
  for (const auto& b : bodies_)
    for (const auto& probe : b.spec.probes) {
      const Vec3 P = b.worldPoint(probe);
      double w = 0.0, s = 0.0;
      for (std::size_t a = 0; a < ps.nOwned; ++a) {
        if (ps.kindOf(a) != ParticleKind::Fluid) continue;
        double r2 = 0.0;
        for (int d = 0; d < Dim; ++d) r2 += std::pow(ps.x(a, d) - P[d], 2);
        if (r2 >= R * R) continue;
        const double vw = ps.volume(a) * kernel.W(std::sqrt(r2));
        w += vw;
        s += vw * ps.p(a);
      }
      sums.insert(sums.end(), {w, s});
    }
  sumOverRanks(sums.data(), sums.size());
  std::size_t at = 0;
  for (auto& b : bodies_)
    for (double& p : b.probePressure) {
      const double w = sums[at++], s = sums[at++];
      p = w > 0.1 ? s / w : 0.0;  // a probe with (almost) no fluid around it is in the air: ambient
    }
}

template <int Dim>
double RigidBodies<Dim>::kineticEnergy() const {
  double e = 0.0;
  for (const auto& b : bodies_) e += b.translationalEnergy() + b.rotationalEnergy();
  return e;
}

template <int Dim>
double RigidBodies<Dim>::potentialEnergy() const {
  double e = 0.0;
  for (const auto& b : bodies_) e += b.potentialEnergy(gravity_);
  return e;
}

template struct BodySpec<2>;
template struct BodySpec<3>;
template std::vector<BodySpec<2>> bodySpecs<2>(const ParameterList&);
template std::vector<BodySpec<3>> bodySpecs<3>(const ParameterList&);
template std::string describe<2>(const RigidBody<2>&);
template std::string describe<3>(const RigidBody<3>&);
template struct RigidBody<2>;
template struct RigidBody<3>;
template class RigidBodies<2>;
template class RigidBodies<3>;

}  // namespace plunge
