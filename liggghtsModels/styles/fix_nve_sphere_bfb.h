/* fix nve/sphere/bfb: LIGGGHTS's fix nve/sphere (velocity Verlet of finite-size spheres,
 * I = 0.4 m r^2; discs in 2-D) over a C kernel (kernels/integrate/bfbSphereIntegrate.h),
 * optionally with gravity in its kicks.
 *
 *   fix ID group nve/sphere/bfb [gravity <g (m/s2)> vector <x> <y> <z>]
 *
 * Without 'gravity' a run is bit-identical to 'fix ID group nve/sphere'.  With it, to
 * 'fix ... gravity <g> vector <x> <y> <z>' defined as the last force fix and nve/sphere:
 * the kicks use f + m g.  The difference a script may see: atom->f holds the other forces
 * only (a dump of fx, fy, fz shows no weight), and there is no gravity energy for thermo.
 * What it saves is the arithmetic of the two: nve/sphere divides twice per atom in each
 * half step, fix gravity takes a pass of its own over the atoms; here the factors
 * dt/(2m) and dt/(2 I) come from a cache per local atom, checked against the atom's mass
 * and radius.  With 'gravity', a fix gravity or a fix bfb/exchange in the script is an
 * error (the weight twice; bfb/exchange integrates its group itself and has its own
 * 'gravity').  The
 * arguments are parsed by bfb_nve_sphere_args_parse (kernels/args/bfbFixArgs.h). */
#ifdef FIX_CLASS
FixStyle(nve/sphere/bfb, FixNveSphereBfb)
#else
#ifndef BFB_FIX_NVE_SPHERE_BFB_H
#define BFB_FIX_NVE_SPHERE_BFB_H

#include "fix.h"

#include <vector>

extern "C" {
#include "bfbSphereIntegrate.h"
}

namespace LAMMPS_NS {

class FixNveSphereBfb : public Fix {
public:
    FixNveSphereBfb(class LAMMPS *lmp, int narg, char **arg);
    int setmask() override;
    void init() override;
    void initial_integrate(int vflag) override;
    void final_integrate() override;
    void reset_dt() override;

private:
    void prepareStep();
    int integratedCount() const;

    bfb_sphere_step step_;
    std::vector<bfb_sphere_scale> cache_; // per local atom index, validated by mass and radius
    double cacheDt_;                      // the step the cache was filled for, s
};

} // namespace LAMMPS_NS

#endif
#endif
