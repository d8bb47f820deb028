/* pair_style gran/lsd: the paper's linear spring-dashpot contact between particles
 * (Eqs. (10)-(15)), its force loop a C kernel (kernels/contact/bfbLsdContacts.h).
 *
 *   fix         lsd all contact/lsd kn 1000 en 0.9 mu 0.3 ...
 *   pair_style  gran/lsd [simd yes|no] [history_reset contact|neighbor]
 *   pair_coeff  * *
 *
 * The same physics as 'pair_style gran model hooke/stiffness tangential history
 * absolute_damping on' under the same fix contact/lsd: k_n, k_t, eta_n, eta_t and mu per
 * pair of atom types come from that fix (one per script; it also checks the time step).
 * Walls stay LIGGGHTS's fix wall/gran with model hooke/stiffness.  The tangential history
 * is LIGGGHTS's contact history (fix contacthistory, created by the pair style as for
 * LIGGGHTS's own): it moves with the atoms when they re-neighbour or migrate between
 * ranks and is written to and read from restart files.  No energy tracking, no compute
 * pair/gran/local, no fix rigid or freeze masses: the damping is absolute, per type pair.
 * 'simd yes' (the default) evaluates four contacts at a time on CPUs with AVX2, with
 * results bit-identical to 'simd no'.  'history_reset contact' (the default): a pair that
 * stops touching loses its tangential spring; 'neighbor': it keeps it until LIGGGHTS
 * re-neighbours, as hooke/stiffness does, so that runs can be compared bit for bit. */
#ifdef PAIR_CLASS
PairStyle(gran/lsd, PairGranLsd)
#else
#ifndef BFB_PAIR_GRAN_LSD_H
#define BFB_PAIR_GRAN_LSD_H

#include "pair_gran.h"

#include <vector>

extern "C" {
#include "bfbLsdContacts.h"
}

namespace LAMMPS_NS {

class PairGranLsd : public PairGran {
public:
    explicit PairGranLsd(class LAMMPS *lmp);
    void settings(int narg, char **arg) override;
    void init_granular() override;
    bool contact_match(const std::string mtype, const std::string model) override;
    int64_t hashcode() override;
    double stressStrainExponent() override { return 1.0; } // linear spring: F ~ delta^1
    void write_restart_settings(FILE *fp) override;
    void read_restart_settings(FILE *fp, const int major, const int minor) override;

    // Touching pairs in the last force evaluation on this rank.
    long contactsLastStep() const { return contacts_; }

protected:
    void compute_force(int eflag, int vflag, int addflag) override;

private:
    int ntypes1_;
    int simd_;
    int keepHistory_; // history_reset neighbor
    std::vector<double> kn_, kt_, etaN_, etaT_, mu_; // per type pair, [a * ntypes1 + b]
    std::vector<unsigned char> wallType_;            // per type: fix contact/lsd's wall_type
    std::vector<bfb_lsd_contact_force> records_;     // per contact forces, for the virial only
    long contacts_;
    bigint radiusCheckedAtBuild_; // neighbor->ncalls when the radii were last compared
    int radiusCheckedAtoms_;
    double uniformRadius_;        // m, > 0: every local and ghost atom has it
};

} // namespace LAMMPS_NS

#endif
#endif
