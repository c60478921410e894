/* pair_style hertz/mindlin/2d: the frictional contact law of Lemaitre, Mondal,
 * Procaccia & Roy, Phys. Rev. B 103, 054110 (2021), Sec. II, for disks in 2D.  The law
 * itself is contact_law.h (hm2d::evaluate_contact); this class is its LAMMPS plumbing:
 * settings, the neighbour loop, the contact history, the stability checks.
 *
 *   normal:      F_n = k_n' sqrt(D R) D n - (gamma_n' sqrt(D R) / 2) v_n        Eq. (forces)
 *   history:     dDt/dt = v_ij . t_ij - (w_i + w_j) r_ij / 2                     Eq. (rotation)
 *   tangential:  F_t = -k_t' sqrt(D R) Dt t - (gamma_t' sqrt(D R) / 2) v_t      Eq. (forces)
 *                model A: |F_t| capped at mu F_n, history rescaled (slip)        Eq. (Coulomb)
 *                model B: smooth approach to the cap                             Eq. (Ft)
 *   torque:      tau_ij = -(r_ij x F_t) . e_z / 2, the same on i and j          Eq. (total)
 *   (option `rolling radius_weighted`: R_i w_i + R_j w_j in the history and torques
 *    -R_i F_t on i, -R_j F_t on j, the convention of LAMMPS's granular styles)
 *
 * History.  The scalar history Dt is symmetric in (i, j).  During a run it lives in
 * an array parallel to the neighbour list (read and written in order, as LAMMPS's
 * fix neigh/history does).  Whenever atoms may move between ranks or in memory
 * (before each reneighbouring) and at the end of every run, the companion fix
 * `hm2d/history` copies it to per-atom arrays of a `fix property/atom` (partner tag
 * and Dt for each contact of each grain); after the neighbour list is rebuilt it is
 * read back from them.  So the history moves with atoms between MPI ranks, is
 * permuted by atom sorting, survives periodic wrapping, is written to restart files,
 * and can be read and set from Python between runs.
 * Requires `newton off` (each rank keeps the history of the grains it owns) and
 * `comm_modify vel yes`. */
#ifndef HM2D_PAIR_HERTZ_MINDLIN_2D_H
#define HM2D_PAIR_HERTZ_MINDLIN_2D_H

#include "contact_law.h"
#include "shared_names.h"
#include "fix.h"
#include "pair.h"

#include <string>
#include <vector>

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

  void history_to_atoms();    // neighbour-list history -> per-atom arrays (fix hm2d/history)

 private:
  hm2d::LawParameters law_;    // contact-law constants (config/engine.yaml: units and reasons)
  bool model_given_;           // pair_style named the model (A or B)
  double steps_per_collision_;    // minimum MD steps per Hertz collision
  double max_overlap_;            // largest overlap / smaller radius before "runaway"
  int check_every_;               // steps between global stability checks

  // diagnostics, sampled and reduced over ranks every check_every_ steps
  double local_max_omega2_;     // largest contact frequency^2 at the checked step
  double local_max_overlap_;    // largest overlap / min radius at the checked step
  int local_nonfinite_;         // 1 if a non-finite force was seen since the last check
  double extra_[2];             // pvector: contacts, sliding contacts (summed by compute pair)

  // history: per neighbour-list entry during a run, per atom between rebuilds
  int idx_partner_, idx_tangential_;    // indices of the two darrays in atom->darray
  std::vector<int> first_;           // first_[ii]: offset of neighbour entries of ilist[ii]
  std::vector<double> pair_tangential_;    // Dt of each neighbour entry (0 when not touching)
  std::vector<char> pair_touch_;     // 1 if the entry was in contact at the last compute
  bool list_synced_;                 // pair arrays match the current neighbour list
  std::string fix_id_, sync_fix_id_;

  void allocate();
  void locate_history();
  void history_from_atoms();
  template <class Visit> void for_each_listed_pair(Visit visit) const;
  void stability_check();
};

// fix hm2d/history: created by the pair style; calls history_to_atoms() before
// atoms are exchanged or sorted, and at the end of each run.
class FixHM2DHistory : public Fix {
 public:
  FixHM2DHistory(class LAMMPS *, int, char **);
  int setmask() override;
  void pre_exchange() override;
  void post_run() override;

 private:
  void sync();
};

}    // namespace LAMMPS_NS

#endif
