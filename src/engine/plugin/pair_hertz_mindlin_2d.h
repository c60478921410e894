/* pair_style hertz/mindlin/2d: the frictional contact law of Lemaitre, Mondal,
 * Procaccia & Roy, Phys. Rev. B 103, 054110 (2021), Sec. II, for disks in 2D.
 *
 *   normal:      F_n = k_n' sqrt(D R) D n - (gamma_n' sqrt(D R) / 2) v_n        Eq. (forces)
 *   history:     dDt/dt = v_ij . t_ij - (w_i + w_j) r_ij / 2                     Eq. (rotation)
 *   tangential:  F_t = -k_t' sqrt(D R) Dt t - (gamma_t' sqrt(D R) / 2) v_t      Eq. (forces)
 *                model A: |F_t| capped at mu F_n, history rescaled (slip)        Eq. (Coulomb)
 *                model B: smooth approach to the cap                             Eq. (Ft)
 *   torque:      tau_ij = -(r_ij x F_t) . e_z / 2, the same on i and j          Eq. (total)
 *
 * The scalar history Dt is symmetric in (i, j); each grain keeps, for each of its
 * contacts, the partner's tag and Dt in per-atom arrays owned by a
 * `fix property/atom`, so the history moves with atoms between MPI ranks, is
 * permuted by atom sorting, survives reneighbouring and periodic wrapping, and is
 * written to restart files.  Requires `newton off` and `comm_modify vel yes`. */
#ifndef HM2D_PAIR_HERTZ_MINDLIN_2D_H
#define HM2D_PAIR_HERTZ_MINDLIN_2D_H

#include "pair.h"

#include <string>

namespace LAMMPS_NS {

class PairHertzMindlin2D : public Pair {
 public:
  explicit PairHertzMindlin2D(class LAMMPS *);
  ~PairHertzMindlin2D() override;

  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;

  static constexpr int MAXCONTACT = 16;    // contacts per grain kept in the history

 private:
  // contact-law parameters (see the config file for units and reasons)
  double kn_, kt_;            // k_n', k_t'   [force / length^(3/2)]
  double gamman_, gammat_;    // gamma_n', gamma_t' [mass / (time length^(1/2))]
  double mu_;                 // Coulomb coefficient
  int model_;                 // 0 = model A (abrupt), 1 = model B (smooth, Eq. Ft)
  int cap_total_;             // 1: cap uses elastic + damping normal force, 0: elastic only
  double steps_per_collision_;    // minimum MD steps per Hertz collision
  double max_overlap_;            // largest overlap / smaller radius before "runaway"
  int check_every_;               // steps between global stability checks

  // per-step diagnostics, reduced over ranks every check_every_ steps
  double local_max_omega2_;     // largest contact frequency^2 seen since last check
  double local_max_overlap_;    // largest overlap / min radius seen since last check
  int local_nonfinite_;         // 1 if a non-finite force was seen
  double extra_[2];             // pvector: contacts, sliding contacts (summed by compute pair)

  // history storage
  int idx_partner_, idx_shear_;    // indices of the two darrays in atom->darray
  int nmax_touched_;
  char *touched_;                  // slot seen this step [nmax * MAXCONTACT]
  std::string fix_id_;

  void allocate();
  void locate_history();
  void stability_check();
  static int find_slot(const double *partners, double tag);
  static int new_slot(double *partners, double *shear, double tag);
};

}    // namespace LAMMPS_NS

#endif
