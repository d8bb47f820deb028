/* fix contact/lsd: the paper's linear spring-dashpot contact (Eqs. (10)-(15)) on top of
 * LIGGGHTS's 'pair_style gran model hooke/stiffness' and 'fix wall/gran'.
 *
 *   fix ID group contact/lsd kn 1000 en 0.9 mu 0.3
 *       [kt <N/m> | kt_ratio <kt/kn, default 2/7>] [et <default en>]
 *       [dt_fraction <N, default 50>]
 *       [type <t> radius <m> density <kg/m3>] ...   (size classes; else read from atoms)
 *       [wall_type <t>] ...                        (atom types of wall meshes/primitives)
 *
 * It computes per pair of atom types k_n, k_t, eta_n, eta_t (bfbLsd.h) and mu, and
 * creates the property/global fixes kn, kt, gamman_abs, gammat_abs, gamman, gammat and
 * coefficientFriction, so that hooke/stiffness works with or without
 * 'absolute_damping on'.  It prints t_col per type pair and for the walls, and at
 * every run stops with an error if the time step exceeds min t_col / dt_fraction.
 * Define it after create_box and before pair_style gran / fix wall/gran; one per script.
 * The arguments are parsed by bfb_contact_lsd_args_parse (kernels/args/bfbFixArgs.h). */
#ifndef BFB_FIX_CONTACT_LSD_H
#define BFB_FIX_CONTACT_LSD_H

#include "fix.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixContactLsd : public Fix {
public:
    FixContactLsd(class LAMMPS *lmp, int narg, char **arg);
    int setmask() override;
    void post_create() override;
    void init() override;

    // Smallest normal collision time over all pairs that can meet, s.
    double minimumCollisionTime() const { return minCollisionTime_; }

    // k_n, k_t (N/m), eta_n, eta_t (kg/s) and mu of every pair of atom types a, b
    // (1..ntypes) at [a * ntypes1 + b], for pair_style gran/lsd; ntypes1 = ntypes + 1.
    void fillContactTable(int ntypes1, double *kn, double *kt, double *etaN, double *etaT, double *mu) const;

    // true if atom type t (1..ntypes) is a 'wall_type': walls' (fix wall/gran), no particles'.
    bool isWallType(int t) const { return t >= 1 && t <= ntypes_ && isWall_[t]; }

private:
    void readTypeSizesFromAtoms();
    void computePairs();
    void addPropertyGlobal(const char *name, const std::vector<double> &perTypePair);
    void report() const;

    int ntypes_;
    double kn_, kt_, en_, et_, mu_; // N/m, N/m, -, -, -
    double dtFraction_;
    std::vector<double> radius_, density_;   // per type (index 1..ntypes), m, kg/m3
    std::vector<unsigned char> isWall_, sizeGiven_;
    // Per type pair (row-major, ntypes x ntypes, types 1..ntypes).
    std::vector<double> pairKn_, pairKt_, pairEtaN_, pairEtaT_, pairRateN_, pairRateT_,
        pairMu_, pairTcol_, pairMeff_;
    double minCollisionTime_;
    std::vector<std::string> createdFixIds_;
};

} // namespace LAMMPS_NS

#endif
