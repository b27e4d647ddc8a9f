#include "optim/synthetic_problem.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <random>

#include "optim/stability_constraints.hpp"

namespace girdle {

namespace {

constexpr int kBodies = 7;
constexpr int kNv = 6 * kBodies;

/// A quantity that varies smoothly in time: base + amp · sin(ω t + φ).
struct Wave {
  double base = 0, amp = 0, omega = 0, phase = 0;
  double at(double t) const { return base + amp * std::sin(omega * t + phase); }
};

struct Gen {
  std::mt19937 rng;
  explicit Gen(unsigned seed) : rng(seed) {}
  double uni(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
  Vec3 unit() {
    std::normal_distribution<double> n(0.0, 1.0);
    return Vec3(n(rng), n(rng), n(rng)).normalized();
  }
  Wave wave(double base, double amp, double period) {
    return {base, amp, 2.0 * std::numbers::pi / period * uni(0.5, 1.5), uni(0.0, 2.0 * std::numbers::pi)};
  }
  /// A vector whose components are waves.
  std::array<Wave, 3> vec(double scale, double amp, double period) {
    const Vec3 b = scale * unit();
    return {wave(b.x(), amp, period), wave(b.y(), amp, period), wave(b.z(), amp, period)};
  }
};

Vec3 at(const std::array<Wave, 3>& w, double t) { return Vec3(w[0].at(t), w[1].at(t), w[2].at(t)); }

enum class Kind { WeldGround, Weld, Spherical, Revolute, Contact };
struct Joint {
  Kind kind;
  int a, b;  // a = −1: ground
  std::array<Wave, 3> s_a, s_b, axis, normal;
};

struct MusclePath {
  int origin, insertion;
  std::array<Wave, 3> dir, p_o, p_i;
  double f0, l0, cos_alpha;
  Wave fl, a_ref, passive;
};

}  // namespace

SyntheticSharingProblem makeSyntheticSharingProblem(const SyntheticSharingSpec& spec) {
  Gen g(spec.seed);
  const double T = spec.duration_s;
  const int n = spec.frames, m = spec.muscles;
  std::vector<Joint> joints;
  auto joint = [&](Kind kind, int a, int b) {
    Joint j{kind, a, b, g.vec(0.04, 0.004, T), g.vec(0.04, 0.004, T), g.vec(1.0, 0.05, T), g.vec(1.0, 0.05, T)};
    joints.push_back(j);
  };
  joint(Kind::WeldGround, -1, 0);
  joint(Kind::Weld, 0, 1);
  joint(Kind::Spherical, 0, 2);  // SC
  joint(Kind::Spherical, 2, 3);  // AC
  joint(Kind::Spherical, 3, 4);  // GH
  joint(Kind::Revolute, 4, 5);   // HU
  joint(Kind::Revolute, 5, 6);   // RU
  joint(Kind::Contact, 1, 3);    // TS
  joint(Kind::Contact, 1, 3);    // AI
  const int k = 6 + 6 + 3 + 3 + 3 + 5 + 5 + 1 + 1;

  // Muscles: origin → insertion pairs in the proportions of the shoulder model.
  const std::array<std::pair<int, int>, 9> pairs = {{{0, 3}, {0, 3}, {0, 2}, {3, 4}, {3, 4}, {2, 4}, {0, 4}, {3, 5}, {4, 6}}};
  std::vector<MusclePath> muscles;
  for (int i = 0; i < m; ++i) {
    const auto [o, ins] = pairs[static_cast<std::size_t>(i) % pairs.size()];
    MusclePath mp;
    mp.origin = o;
    mp.insertion = ins;
    mp.dir = g.vec(1.0, 0.1, T);
    mp.p_o = g.vec(0.06, 0.005, T);
    mp.p_i = g.vec(0.06, 0.005, T);
    mp.f0 = g.uni(100.0, 1500.0);
    mp.l0 = g.uni(0.05, 0.2);
    mp.cos_alpha = std::cos(g.uni(0.0, 0.35));
    mp.fl = g.wave(0.8, 0.15, T);
    // a*: about a third of the muscles idle, the others between 0 and 0.3.
    mp.a_ref = (i % 3 == 2) ? Wave{} : g.wave(0.15, 0.12, T);
    mp.passive = g.wave(2.0, 1.5, T);
    muscles.push_back(mp);
  }
  const std::array<Wave, 3> gh_normal = g.vec(1.0, 0.05, T), gh_zero = g.vec(1.0, 0.05, T);
  const std::array<Wave, 3> gh_shear = g.vec(0.08, 0.05, T);
  const Wave gh_compression = g.wave(300.0, 150.0, T);
  const std::array<Wave, 2> st_comp = {g.wave(60.0, 40.0, T), g.wave(60.0, 40.0, T)};
  std::vector<Wave> lam_ref(k), mvdot(kNv);
  for (Wave& w : lam_ref) w = g.wave(0.0, 100.0, T);
  for (Wave& w : mvdot) w = g.wave(0.0, 2.0, T);

  SyntheticSharingProblem out;
  SharingProblem& p = out.problem;
  p.muscles.resize(m);
  for (int i = 0; i < m; ++i) {
    SharingMuscle& mu = p.muscles[i];
    mu.name = "M" + std::to_string(i);
    const PcsaAndVolume pv = pcsaAndVolumeFromSpecificTension(muscles[i].f0, muscles[i].l0);
    mu.pcsa = pv.pcsa;
    mu.volume = pv.volume;
  }
  for (int b = 0; b < kBodies; ++b)
    for (const char* c : {"x", "y", "z", "wx", "wy", "wz"}) p.coordinate_labels.push_back("B" + std::to_string(b) + "." + c);
  out.reference_activations.resize(m, n);
  out.reference_multipliers.resize(k, n);
  p.frames.resize(n);

  for (int t = 0; t < n; ++t) {
    const double time = n > 1 ? T * t / (n - 1) : 0.0;
    SharingFrame& f = p.frames[t];
    f.time_s = time;
    std::vector<Eigen::Triplet<double>> phi;  // Φ_v (k × n_v)
    int row = 0;
    auto put = [&](int r, int body, int c0, const Eigen::MatrixXd& block) {
      if (body < 0) return;
      for (int i = 0; i < block.rows(); ++i)
        for (int j = 0; j < block.cols(); ++j)
          if (block(i, j) != 0.0) phi.emplace_back(r + i, 6 * body + c0 + j, block(i, j));
    };
    for (const Joint& j : joints) {
      const Vec3 sa = at(j.s_a, time), sb = at(j.s_b, time);
      switch (j.kind) {
        case Kind::WeldGround:
          put(row, j.b, 0, -Mat3::Identity());
          put(row, j.b, 3, skew(sb));
          put(row + 3, j.b, 3, -Mat3::Identity());
          row += 6;
          break;
        case Kind::Weld:
          put(row, j.a, 0, Mat3::Identity());
          put(row, j.a, 3, -skew(sa));
          put(row, j.b, 0, -Mat3::Identity());
          put(row, j.b, 3, skew(sb));
          put(row + 3, j.a, 3, Mat3::Identity());
          put(row + 3, j.b, 3, -Mat3::Identity());
          row += 6;
          break;
        case Kind::Spherical:
          put(row, j.a, 0, Mat3::Identity());
          put(row, j.a, 3, -skew(sa));
          put(row, j.b, 0, -Mat3::Identity());
          put(row, j.b, 3, skew(sb));
          row += 3;
          break;
        case Kind::Revolute: {
          put(row, j.a, 0, Mat3::Identity());
          put(row, j.a, 3, -skew(sa));
          put(row, j.b, 0, -Mat3::Identity());
          put(row, j.b, 3, skew(sb));
          const Vec3 h = at(j.axis, time).normalized();
          const Vec3 u = h.unitOrthogonal(), v = h.cross(u);
          Eigen::Matrix<double, 2, 3> rot;
          rot.row(0) = u.transpose();
          rot.row(1) = v.transpose();
          put(row + 3, j.a, 3, rot);
          put(row + 3, j.b, 3, -rot);
          row += 5;
          break;
        }
        case Kind::Contact: {
          const Vec3 nn = at(j.normal, time).normalized();
          Eigen::Matrix<double, 1, 3> r1 = nn.transpose(), r2 = (sb.cross(nn)).transpose();
          put(row, j.a, 0, -r1);
          put(row, j.b, 0, r1);
          put(row, j.b, 3, r2);
          row += 1;
          break;
        }
      }
    }
    f.constraint_jacobian.resize(k, kNv);
    f.constraint_jacobian.setFromTriplets(phi.begin(), phi.end());

    std::vector<Eigen::Triplet<double>> q;
    f.active_tendon_coefficient.resize(m);
    f.active_fibre_coefficient.resize(m);
    f.passive_tendon_force.resize(m);
    for (int i = 0; i < m; ++i) {
      const MusclePath& mp = muscles[i];
      const Vec3 d = at(mp.dir, time).normalized();  // pull on the insertion, towards the origin
      const Vec3 po = at(mp.p_o, time), pi = at(mp.p_i, time);
      const Vec3 fi = d, fo = -d;
      const Vec3 mi = pi.cross(fi), mo = po.cross(fo);
      for (int c = 0; c < 3; ++c) {
        q.emplace_back(6 * mp.insertion + c, i, fi[c]);
        q.emplace_back(6 * mp.insertion + 3 + c, i, mi[c]);
        q.emplace_back(6 * mp.origin + c, i, fo[c]);
        q.emplace_back(6 * mp.origin + 3 + c, i, mo[c]);
      }
      const double fl = std::clamp(mp.fl.at(time), 0.3, 1.0);
      f.active_fibre_coefficient[i] = mp.f0 * fl;
      f.active_tendon_coefficient[i] = mp.f0 * fl * mp.cos_alpha;
      f.passive_tendon_force[i] = std::max(0.0, mp.passive.at(time));
      out.reference_activations(i, t) = std::clamp(mp.a_ref.at(time), 0.0, 0.3);
    }
    f.unit_tension_force.resize(kNv, m);
    f.unit_tension_force.setFromTriplets(q.begin(), q.end());

    // λ*: random, with the GH force inside the polygon and ST compressive.
    Eigen::VectorXd lam(k);
    for (int j = 0; j < k; ++j) lam[j] = lam_ref[j].at(time);
    GlenohumeralStabilitySpec gh;
    gh.multiplier_offset = out.gh_multiplier_offset;
    gh.reaction_sign = glenohumeralReactionSign(true);
    gh.glenoid.normal_G = at(gh_normal, time);
    gh.glenoid.zero_direction_G = at(gh_zero, time);
    const GlenoidFrame gf = gh.glenoid.orthonormalised();
    const double c = std::max(50.0, gh_compression.at(time));
    Vec3 shear = at(gh_shear, time);
    shear -= shear.dot(gf.normal_G) * gf.normal_G;  // ratio |shear| ≤ 0.13 < 0.27 (smallest edge distance)
    lam.segment<3>(gh.multiplier_offset) = c * gf.normal_G - c * shear;  // R = σλ, load on glenoid −R
    std::array<ScapulothoracicContactSpec, 2> st;
    for (int s = 0; s < 2; ++s) {
      st[s].name = s == 0 ? "TS" : "AI";
      st[s].multiplier_row = out.st_rows[s];
      st[s].force_per_unit_multiplier = 1.0;
      lam[out.st_rows[s]] = -std::max(10.0, st_comp[s].at(time));
    }
    out.reference_multipliers.col(t) = lam;

    f.inertial_force.resize(kNv);
    for (int c2 = 0; c2 < kNv; ++c2) f.inertial_force[c2] = mvdot[c2].at(time);
    // g chosen so that (a*, λ*) balances: Φᵀλ* − Σ a* C Q = g − M v̇ + Σ P Q.
    const Eigen::VectorXd a_ref = out.reference_activations.col(t);
    f.applied_force = f.constraint_jacobian.transpose() * lam -
                      f.unit_tension_force * a_ref.cwiseProduct(f.active_tendon_coefficient) + f.inertial_force -
                      f.unit_tension_force * f.passive_tendon_force;

    if (spec.glenohumeral_stability) addGlenohumeralStability(f, m, gh);
    if (spec.scapulothoracic_compression)
      for (const ScapulothoracicContactSpec& s : st) addScapulothoracicCompression(f, s);
  }
  if (spec.reserves) addCoordinateReserves(p, 1.0, spec.reserve_weight);
  return out;
}

}  // namespace girdle
