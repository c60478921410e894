/* The paper's contact law for one contact (Lemaitre, Mondal, Procaccia & Roy, Phys. Rev.
 * B 103, 054110 (2021), Sec. II), free of LAMMPS: the pair style is the plumbing around
 * it.  It mirrors src/engine/contact_law.py (evaluate_contacts) name for name, and
 * contact_frequency_squared mirrors src/engine/timestep.py; tests/test_plugin_vs_reference.py
 * checks that the two sides give the same forces, and tests/test_plugin_abi.py that they
 * name the same options.
 *
 * For a contact between disks i and j (r_ij = r_i - r_j, n_ij = r_ij/|r_ij|, t_ij = n_ij
 * rotated by +pi/2, Delta = R_i + R_j - |r_ij| > 0, R_ij = R_i R_j/(R_i + R_j)):
 *   history      dDt/dt = v_ij . t_ij - (w_i + w_j) |r_ij| / 2                 Eq. (rotation)
 *   normal       F_n = k_n' sqrt(Delta R_ij) Delta - gamma_n' sqrt(Delta R_ij) v_n / 2   Eq. (forces)
 *   tangential   F_t = -k_t' sqrt(Delta R_ij) Dt - gamma_t' sqrt(Delta R_ij) v_t / 2    Eq. (forces)
 *                model A: |F_t| capped at mu F_n, history rescaled (slip)   Eq. (Coulomb)
 *                model B: smooth approach to the cap                        Eq. (Ft)
 *   torque       tau_ij = -|r_ij| F_t / 2 on i and on j                      Eq. (total)
 * (rolling RadiusWeighted: R_i w_i + R_j w_j in the history, torques -R_i F_t, -R_j F_t.)
 *
 * Every expression keeps the operation order of the plugin it was taken from, so that
 * the forces are the same bits (and exactly symmetric under i <-> j, so that two MPI
 * ranks sharing a contact agree). */
#ifndef HM2D_CONTACT_LAW_H
#define HM2D_CONTACT_LAW_H

#include <cmath>

namespace hm2d {

enum class Model { A, B };                   // "A": abrupt Coulomb limit; "B": smooth, Eq. (Ft)
enum class Cap { Elastic, Total };           // cap on mu times the elastic or the total normal force
enum class Rolling { Paper, RadiusWeighted };    // lever |r_ij|/2 on both, or R_i and R_j

// contact-law constants (values and reasons in config/engine.yaml); contact_law.LawParameters
struct LawParameters {
  double kn = -1.0, kt = -1.0;              // k_n', k_t'   [force / length^(3/2)]
  double gamma_n = 0.0, gamma_t = 0.0;      // gamma_n', gamma_t' [mass / (time length^(1/2))]
  double mu = -1.0;                         // Coulomb coefficient
  Model model = Model::A;
  Cap cap = Cap::Elastic;
  Rolling rolling = Rolling::Paper;
};

// what the law reads of one contact
struct ContactState {
  double r;                          // |r_ij|
  double radius_i, radius_j;         // R_i, R_j
  double vn;                         // v_ij . n_ij
  double vij_t;                      // v_ij . t_ij
  double omega_i, omega_j;           // spins (z)
  double tangential_displacement;    // Dt stored for the contact
};

// what it gives; contact_law.Contacts, one entry
struct Contact {
  double overlap;                    // Delta^(n)
  double kn, kt;                     // k_n' sqrt(Delta R_ij), k_t' sqrt(Delta R_ij)
  double normal_force;               // F_n along n_ij (elastic + damping)
  double cap;                        // mu times the capped normal force
  double tangential_force;           // F_t along t_ij
  double tangential_displacement;    // Dt after the update (and slip rescaling)
  double lever_i, lever_j;           // torque levers: tau_i = -lever_i F_t
  bool sliding;                      // |F_t| at the Coulomb limit
};

/* The forces of one contact; with update_history, Dt first advances by one step dt of
 * Eq. (rotation) (inside a time step), otherwise the forces of the current state (the
 * set-up of a run). */
inline Contact evaluate_contact(const LawParameters &law, const ContactState &c, double dt, bool update_history)
{
  Contact out;
  const double radsum = c.radius_i + c.radius_j;
  out.overlap = radsum - c.r;
  const double reff = c.radius_i * c.radius_j / radsum;
  const double root = std::sqrt(out.overlap * reff);
  out.kn = law.kn * root;
  out.kt = law.kt * root;
  const double gn = law.gamma_n * root, gt = law.gamma_t * root;

  const bool radius_weighted = law.rolling == Rolling::RadiusWeighted;
  const double spin = radius_weighted ? c.radius_i * c.omega_i + c.radius_j * c.omega_j
                                      : 0.5 * (c.omega_i + c.omega_j) * c.r;
  const double vt = c.vij_t - spin;

  const double fn_elastic = out.kn * out.overlap;
  const double fn = fn_elastic - 0.5 * gn * c.vn;
  out.normal_force = fn;
  const double capped = law.cap == Cap::Total ? fn : fn_elastic;
  out.cap = law.mu * (capped > 0.0 ? capped : 0.0);    // not std::max: NaN and -0 go to +0 as before
  const double cap = out.cap;

  double s = c.tangential_displacement;
  if (update_history) s += vt * dt;

  double ft;
  bool sliding = false;
  if (law.model == Model::A) {
    ft = -out.kt * s - 0.5 * gt * vt;
    if (std::fabs(ft) > cap) {
      ft = std::copysign(cap, ft);
      s = -ft / out.kt;    // spring force equals the cap
      sliding = true;
    }
  } else {    // |F_t| reaches the cap at |s| = t* = cap / k_t
    const double tstar = cap / out.kt;
    double spring;
    if (std::fabs(s) >= tstar) {
      s = std::copysign(tstar, s);
      spring = -std::copysign(cap, s);
      sliding = true;
    } else {
      const double u = std::fabs(s) / tstar;
      spring = -out.kt * (1.0 + u - u * u) * s;
    }
    ft = spring - 0.5 * gt * vt;
    if (std::fabs(ft) > cap) {
      ft = std::copysign(cap, ft);
      sliding = true;
    }
  }
  out.tangential_force = ft;
  out.tangential_displacement = s;
  out.sliding = sliding;
  out.lever_i = radius_weighted ? c.radius_i : 0.5 * c.r;
  out.lever_j = radius_weighted ? c.radius_j : out.lever_i;
  return out;
}

// Hertz energy of the contact: (2/5) k_n' sqrt(R) Delta^(5/2) plus the tangential spring's
inline double contact_energy(const LawParameters &law, const Contact &c)
{
  const double s = c.tangential_displacement;
  double energy = 0.4 * c.kn * c.overlap * c.overlap;
  if (law.model == Model::A || c.cap <= 0.0) return energy + 0.5 * c.kt * s * s;
  const double tstar = c.cap / c.kt, as = std::fabs(s);
  return energy + c.kt * (0.5 * s * s + as * s * s / (3.0 * tstar) - s * s * s * s / (4.0 * tstar * tstar));
}

/* w^2 of the stiffest mode of the contact [1/time^2] (timestep.contact_frequency_squared):
 * normal d(F_n)/d(Delta) = 3/2 k_n over the reduced mass; with friction, the tangential
 * spring over the reduced mass plus lever^2 / I of each grain. */
inline double contact_frequency_squared(const LawParameters &law, const Contact &c, double r, double radius_i,
                                        double radius_j, double mass_i, double mass_j)
{
  const double inv_m = 1.0 / mass_i + 1.0 / mass_j;
  const double inv_i = 2.0 / (mass_i * radius_i * radius_i) + 2.0 / (mass_j * radius_j * radius_j);
  double omega2 = 1.5 * c.kn * inv_m;
  const double rot = law.rolling == Rolling::RadiusWeighted ? 2.0 / mass_i + 2.0 / mass_j : 0.25 * r * r * inv_i;
  if (law.mu > 0.0) {
    const double tangential = (law.model == Model::B ? 4.0 / 3.0 : 1.0) * c.kt * (inv_m + rot);
    omega2 = omega2 > tangential ? omega2 : tangential;
  }
  return omega2;
}

}    // namespace hm2d

#endif
