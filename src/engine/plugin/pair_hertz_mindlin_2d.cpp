/* pair_style hertz/mindlin/2d -- see pair_hertz_mindlin_2d.h for the law. */
#include "pair_hertz_mindlin_2d.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "input.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"
#include "variable.h"

#include <mpi.h>

#include <cmath>

using namespace LAMMPS_NS;
namespace names = hm2d::names;

namespace {
constexpr double PI = 3.14159265358979323846;
constexpr int MAXC = hm2d::names::MAXCONTACT;

// slot of partner `tag` in a grain's history (partners are packed, 0 ends the list)
inline int find_slot(const double *partners, double tag)
{
  for (int k = 0; k < MAXC && partners[k] != 0.0; k++)
    if (partners[k] == tag) return k;
  return -1;
}

inline int new_slot(double *partners, double *tangential, double tag)
{
  for (int k = 0; k < MAXC; k++)
    if (partners[k] == 0.0) {
      partners[k] = tag;
      tangential[k] = 0.0;
      return k;
    }
  return -1;
}
}    // namespace

PairHertzMindlin2D::PairHertzMindlin2D(LAMMPS *lmp) :
    Pair(lmp), model_given_(false), steps_per_collision_(20.0), max_overlap_(0.2), check_every_(100),
    local_max_omega2_(0.0), local_max_overlap_(0.0), local_nonfinite_(0), idx_partner_(-1),
    idx_tangential_(-1), list_synced_(false), fix_id_(hm2d::names::HISTORY_FIX), sync_fix_id_("HM2D_SYNC")
{
  single_enable = 0;
  restartinfo = 0;                 // the driver re-issues pair_style after read_restart
  no_virial_fdotr_compute = 1;     // forces are not central: tally F (x) r per contact
  finitecutflag = 1;
  nextra = 2;
  pvector = extra_;
  extra_[0] = extra_[1] = 0.0;
}

PairHertzMindlin2D::~PairHertzMindlin2D()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
  if (modify && modify->get_fix_by_id(sync_fix_id_)) modify->delete_fix(sync_fix_id_);
}

void PairHertzMindlin2D::allocate()
{
  allocated = 1;
  const int n = atom->ntypes + 1;
  memory->create(setflag, n, n, "hm2d:setflag");
  memory->create(cutsq, n, n, "hm2d:cutsq");
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) setflag[i][j] = 0;
}

/* pair_style hertz/mindlin/2d kn K kt K gamma_n G gamma_t G mu MU model A|B
 *            [cap elastic|total] [rolling paper|radius_weighted]
 *            [steps_per_collision N] [max_overlap X]
 *            [check_every N]
 * Issuing it again with the same style only changes the settings: the contact
 * history is kept (used by the friction-switch protocol). */
void PairHertzMindlin2D::settings(int narg, char **arg)
{
  if (narg % 2 != 0) error->all(FLERR, "pair_style hertz/mindlin/2d: keywords come in key/value pairs");
  for (int iarg = 0; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    const char *val = arg[iarg + 1];
    if (key == "kn") law_.kn = utils::numeric(FLERR, val, false, lmp);
    else if (key == "kt") law_.kt = utils::numeric(FLERR, val, false, lmp);
    else if (key == "gamma_n") law_.gamma_n = utils::numeric(FLERR, val, false, lmp);
    else if (key == "gamma_t") law_.gamma_t = utils::numeric(FLERR, val, false, lmp);
    else if (key == "mu") law_.mu = utils::numeric(FLERR, val, false, lmp);
    else if (key == "model") {
      const std::string m = val;
      model_given_ = true;
      if (m == "A") law_.model = hm2d::Model::A;
      else if (m == "B") law_.model = hm2d::Model::B;
      else error->all(FLERR, "pair_style hertz/mindlin/2d: unknown model '{}' (expected A or B)", m);
    } else if (key == "cap") {
      const std::string c = val;
      if (c == "elastic") law_.cap = hm2d::Cap::Elastic;
      else if (c == "total") law_.cap = hm2d::Cap::Total;
      else error->all(FLERR, "pair_style hertz/mindlin/2d: cap must be 'elastic' or 'total', not '{}'", c);
    } else if (key == "rolling") {
      const std::string c = val;
      if (c == "paper") law_.rolling = hm2d::Rolling::Paper;
      else if (c == "radius_weighted") law_.rolling = hm2d::Rolling::RadiusWeighted;
      else error->all(FLERR, "pair_style hertz/mindlin/2d: rolling must be 'paper' or 'radius_weighted', not '{}'", c);
    } else if (key == "steps_per_collision") steps_per_collision_ = utils::numeric(FLERR, val, false, lmp);
    else if (key == "max_overlap") max_overlap_ = utils::numeric(FLERR, val, false, lmp);
    else if (key == "check_every") check_every_ = utils::inumeric(FLERR, val, false, lmp);
    else error->all(FLERR, "pair_style hertz/mindlin/2d: unknown keyword '{}'", key);
  }
  if (law_.kn <= 0.0) error->all(FLERR, "pair_style hertz/mindlin/2d: kn must be given and > 0");
  if (law_.kt <= 0.0) error->all(FLERR, "pair_style hertz/mindlin/2d: kt must be given and > 0");
  if (law_.gamma_n < 0.0 || law_.gamma_t < 0.0)
    error->all(FLERR, "pair_style hertz/mindlin/2d: gamma_n and gamma_t must be >= 0");
  if (law_.mu < 0.0)
    error->all(FLERR, "pair_style hertz/mindlin/2d: mu must be given and >= 0 (got {})", law_.mu);
  if (!model_given_) error->all(FLERR, "pair_style hertz/mindlin/2d: model must be given (A or B)");
  if (steps_per_collision_ <= 0.0 || max_overlap_ <= 0.0 || check_every_ < 1)
    error->all(FLERR, "pair_style hertz/mindlin/2d: steps_per_collision, max_overlap, check_every must be > 0");
}

void PairHertzMindlin2D::coeff(int narg, char **arg)
{
  if (narg != 2) error->all(FLERR, "pair_coeff for hertz/mindlin/2d takes only the two type ranges");
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) setflag[i][j] = 1;
}

void PairHertzMindlin2D::init_style()
{
  if (domain->dimension != 2) error->all(FLERR, "pair_style hertz/mindlin/2d needs dimension 2");
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "pair_style hertz/mindlin/2d needs atom_style sphere");
  if (!comm->ghost_velocity)
    error->all(FLERR, "pair_style hertz/mindlin/2d needs 'comm_modify vel yes'");
  if (force->newton_pair)
    error->all(FLERR, "pair_style hertz/mindlin/2d needs 'newton off': each rank updates the "
                      "history of the grains it owns");
  neighbor->add_request(this, NeighConst::REQ_SIZE);
  locate_history();
}

// The history lives in two per-atom arrays of a `fix property/atom`, created
// here on first use with a fixed ID so that read_restart can hand it back.
void PairHertzMindlin2D::locate_history()
{
  int flag = 0, cols = 0;
  idx_partner_ = atom->find_custom(names::PARTNER_ARRAY, flag, cols);
  if (idx_partner_ < 0) {    // standalone use: the Python driver defines the arrays itself
    modify->add_fix(fmt::format("{} all property/atom d2_{} {} d2_{} {} ghost no", fix_id_, names::PARTNER_ARRAY,
                                MAXC, names::TANGENTIAL_ARRAY, MAXC));
    idx_partner_ = atom->find_custom(names::PARTNER_ARRAY, flag, cols);
  }
  if (flag != 1 || cols != MAXC)
    error->all(FLERR, "hertz/mindlin/2d: per-atom array {} has the wrong shape", names::PARTNER_ARRAY);
  idx_tangential_ = atom->find_custom(names::TANGENTIAL_ARRAY, flag, cols);
  if (idx_tangential_ < 0 || flag != 1 || cols != MAXC)
    error->all(FLERR, "hertz/mindlin/2d: per-atom array {} is missing or has the wrong shape",
               names::TANGENTIAL_ARRAY);
  if (!modify->get_fix_by_id(sync_fix_id_)) modify->add_fix(sync_fix_id_ + " all " + names::HISTORY_FIX_STYLE);
  list_synced_ = false;    // a run starts: read the history from the atoms
}

double PairHertzMindlin2D::init_one(int, int)
{
  double maxrad = 0.0;
  for (int i = 0; i < atom->nlocal; i++) maxrad = MAX(maxrad, atom->radius[i]);
  double all = 0.0;
  MPI_Allreduce(&maxrad, &all, 1, MPI_DOUBLE, MPI_MAX, world);
  return 2.0 * all;
}

// Call visit(ii, i, jj, j) for every pair (i, j) of the neighbour list; ii and jj are its
// positions in the list, so the pair's slot in pair_tangential_ is first_[ii] + jj.
template <class Visit> void PairHertzMindlin2D::for_each_listed_pair(Visit visit) const
{
  const int inum = list->inum;
  const int *ilist = list->ilist, *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int *jlist = firstneigh[i];
    for (int jj = 0; jj < numneigh[i]; jj++) visit(ii, i, jj, jlist[jj] & NEIGHMASK);
  }
}

void PairHertzMindlin2D::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  double **x = atom->x, **v = atom->v, **f = atom->f;
  double **omega = atom->omega, **torque = atom->torque;
  const double *radius = atom->radius, *rmass = atom->rmass;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double dt = update->dt;
  const bool update_history = !update->setupflag;    // setup recomputes forces only
  // the stability diagnostics are sampled on the steps that are checked, which keeps
  // their divisions out of the other steps
  const bool check_now = update->setupflag || update->ntimestep % check_every_ == 0;
  if (neighbor->ago == 0 || !list_synced_) history_from_atoms();
  double *pair_tangential = pair_tangential_.data();
  char *pair_touch = pair_touch_.data();

  double ncontact = 0.0, nslide = 0.0;
  for_each_listed_pair([&](int ii, int i, int jj, int j) {
    double &tangential = pair_tangential[first_[ii] + jj];    // this pair's history, Eq. (rotation)
    char &touch = pair_touch[first_[ii] + jj];
    const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1];
    const double rsq = dx * dx + dy * dy;
    const double radsum = radius[i] + radius[j];
    if (rsq >= radsum * radsum) {    // not in contact: Dt restarts at 0 (NaN falls through, flagged below)
      if (update_history) {
        tangential = 0.0;
        touch = 0;
      }
      return;
    }
    // Every quantity below is exactly antisymmetric or symmetric under i <-> j in
    // floating point, so the two ranks that share a contact compute the same bits.
    const double r = std::sqrt(rsq);
    const double rinv = 1.0 / r;
    const double nx = dx * rinv, ny = dy * rinv;    // n_ij = r_ij / |r_ij|
    const double tx = -ny, ty = nx;           // t_ij = n_ij rotated by +pi/2
    const double vx = v[i][0] - v[j][0], vy = v[i][1] - v[j][1];
    const hm2d::ContactState state{r,       radius[i],   radius[j],   vx * nx + vy * ny,
                                   vx * tx + vy * ty, omega[i][2], omega[j][2], tangential};
    const hm2d::Contact c = hm2d::evaluate_contact(law_, state, dt, update_history);
    const double fn = c.normal_force, fs = c.tangential_force;

    if (!std::isfinite(fn) || !std::isfinite(fs)) local_nonfinite_ = 1;

    if (update_history) {
      tangential = c.tangential_displacement;
      touch = 1;
    }

    const double fx = fn * nx + fs * tx, fy = fn * ny + fs * ty;    // F_ij, force on i from j
    const double tau_i = -c.lever_i * fs, tau_j = -c.lever_j * fs;    // Eq. (total)
    {
      f[i][0] += fx;
      f[i][1] += fy;
      torque[i][2] += tau_i;
    }
    if (j < nlocal) {
      f[j][0] -= fx;
      f[j][1] -= fy;
      torque[j][2] += tau_j;
    }

    if (check_now) {    // contact frequencies for the timestep check
      const double omega2 = hm2d::contact_frequency_squared(law_, c, r, radius[i], radius[j], rmass[i], rmass[j]);
      local_max_omega2_ = MAX(local_max_omega2_, omega2);
      local_max_overlap_ = MAX(local_max_overlap_, c.overlap / MIN(radius[i], radius[j]));
    }
    const double weight = (j < nlocal) ? 1.0 : 0.5;
    ncontact += weight;
    if (c.sliding && law_.mu > 0.0) nslide += weight;

    if (evflag) {
      const double evdwl = eflag ? hm2d::contact_energy(law_, c) : 0.0;
      ev_tally_xyz(i, j, nlocal, newton_pair, evdwl, 0.0, fx, fy, 0.0, dx, dy, 0.0);
    }
  });

  extra_[0] = ncontact;
  extra_[1] = nslide;
  if (check_now) stability_check();
}


// Rebuild the neighbour-list history from the per-atom arrays (after the list was
// built, atoms exchanged or sorted, or the arrays set between runs).
void PairHertzMindlin2D::history_from_atoms()
{
  const int inum = list->inum;
  const tagint *tag = atom->tag;
  double **partner = atom->darray[idx_partner_];
  double **tangential = atom->darray[idx_tangential_];
  first_.resize(inum + 1);
  first_[0] = 0;
  for (int ii = 0; ii < inum; ii++) first_[ii + 1] = first_[ii] + list->numneigh[list->ilist[ii]];
  pair_tangential_.assign(first_[inum], 0.0);
  pair_touch_.assign(first_[inum], 0);
  for_each_listed_pair([&](int ii, int i, int jj, int j) {
    const int k = find_slot(partner[i], (double) tag[j]);
    if (k >= 0) {
      pair_tangential_[first_[ii] + jj] = tangential[i][k];
      pair_touch_[first_[ii] + jj] = 1;
    }
  });
  list_synced_ = true;
}

// Write the neighbour-list history into the per-atom arrays of every local grain of
// each contact (a ghost grain's owner writes its own copy).
void PairHertzMindlin2D::history_to_atoms()
{
  if (!list_synced_ || list == nullptr) return;
  const int nlocal = atom->nlocal;
  const tagint *tag = atom->tag;
  double **partner = atom->darray[idx_partner_];
  double **tangential = atom->darray[idx_tangential_];
  for (int i = 0; i < nlocal; i++)
    for (int k = 0; k < MAXC; k++) partner[i][k] = tangential[i][k] = 0.0;
  for_each_listed_pair([&](int ii, int i, int jj, int j) {
    if (!pair_touch_[first_[ii] + jj]) return;
    const double value = pair_tangential_[first_[ii] + jj];
    const int ends[2] = {i, j};
    for (int e = 0; e < 2; e++) {
      const int g = ends[e];
      if (g >= nlocal) continue;
      const int k = new_slot(partner[g], tangential[g], (double) tag[ends[1 - e]]);
      if (k < 0) error->one(FLERR, "hertz/mindlin/2d: grain {} has more than {} contacts", tag[g], MAXC);
      tangential[g][k] = value;
    }
  });
}

FixHM2DHistory::FixHM2DHistory(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
{
  if (narg != 3) error->all(FLERR, "fix {} takes no arguments (it is created by the pair style)", names::HISTORY_FIX_STYLE);
}

int FixHM2DHistory::setmask()
{
  return FixConst::PRE_EXCHANGE | FixConst::POST_RUN;
}

void FixHM2DHistory::sync()
{
  auto *pair = dynamic_cast<PairHertzMindlin2D *>(force->pair);
  if (pair) pair->history_to_atoms();
}

void FixHM2DHistory::pre_exchange()
{
  sync();
}

void FixHM2DHistory::post_run()
{
  sync();
}

// Every check_every steps: stop the run, on every rank with the same message,
// if the timestep is too large for the stiffest contact, an overlap ran away,
// or a force is not finite.
void PairHertzMindlin2D::stability_check()
{
  double local[2] = {local_max_omega2_, local_max_overlap_}, global[2];
  int nonfinite = 0;
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(&local_nonfinite_, &nonfinite, 1, MPI_INT, MPI_MAX, world);
  local_max_omega2_ = local_max_overlap_ = 0.0;
  local_nonfinite_ = 0;

  const double dt = update->dt;
  if (nonfinite)
    error->all(FLERR, "{} hertz/mindlin/2d: non-finite contact force at step {} (the run blew up; "
                      "reduce the timestep or the compression rate)", names::NONFINITE_FORCE, update->ntimestep);
  if (global[1] > max_overlap_)
    error->all(FLERR, "{} hertz/mindlin/2d: runaway overlap at step {}: overlap / radius = {:.4g} > "
                      "max_overlap = {:.4g}", names::RUNAWAY_OVERLAP, update->ntimestep, global[1], max_overlap_);
  if (global[0] > 0.0) {
    const double tcoll = PI / std::sqrt(global[0]);    // Hertz collision time at the current overlaps
    const double dt_safe = tcoll / steps_per_collision_;
    if (dt > dt_safe)
      error->all(FLERR, "{} hertz/mindlin/2d: timestep too large at step {}: dt = {:.4g} but the Hertz "
                        "collision time at the current overlaps is {:.4g}, so with {} steps per "
                        "collision dt must be <= {:.4g}", names::TIMESTEP_REFUSAL, update->ntimestep, dt, tcoll,
                 steps_per_collision_, dt_safe);
    // A driver that wants the safe timestep after a blow-up (whose own message cannot
    // know it) defines "variable <COLLISION_TIME_VARIABLE> internal 0": every check
    // passed stores the collision time there.
    const int ivar = input->variable->find(names::COLLISION_TIME_VARIABLE);
    if (ivar >= 0 && input->variable->internalstyle(ivar)) input->variable->internal_set(ivar, tcoll);
  }
}
