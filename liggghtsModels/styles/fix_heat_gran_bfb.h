/* fix heat/gran/bfb: particle temperature with the heat-transfer modes of the model paper,
 * Eq. (8) and Table 1 (kernels/heat/bfbHeat.h):
 *
 *   fix ID group heat/gran/bfb initial_temperature <T0, K>
 *       [conduction yes|no] [contact_radius paper|liggghts]
 *       [pgp yes|no] [gas_conductivity <W/(m K)> | gas_conductivity atom <property/atom>]
 *           [lens <gas layer / d_p, 0.2>] [min_gap <min conduction distance / d_p, 1e-4>]
 *       [radiation yes|no] [emissivity <0.7 (Table 2)>]
 *           [tenv <K> | tenv atom <property/atom> | tenv mean]
 *       [every <N, 1>] [integration exact|euler] [q_gp yes|no] [pgp_table yes|no] [simd yes|no]
 *       [stiffness_reference <k_ref, N/m>]
 *
 * 'stiffness_reference k_ref' (with 'conduction yes'): a contact softened to run at a
 * longer DEM step overlaps more, and its contact radius, hence q_pp, grows as
 * k_n^(-1/2) for the enduring contacts of a packed bed (bfb_heat_stiffness_correction,
 * bfbHeat.h): q_pp then takes the contact radius the contact would have at k_ref (the
 * paper's Table 2 stiffness, 1000 N/m), R_c (k_n/k_ref)^(1/2), with k_n per type pair
 * from fix contact/lsd.  The static exponent: impacts (R_c ~ k_n^(-1/4)) are
 * under-corrected.  q_pgp keeps the overlap as it is.
 *
 * LIGGGHTS's thermal conventions (as fix heat/gran): per-atom property/atom Temp (K),
 * heatFlux (W) and heatSource (W), created here if missing; property/global
 * thermalCapacity (J/(kg K)) and, for conduction, thermalConductivity (W/(m K)), both
 * peratomtype.  Each step: heatFlux is zeroed in initial_integrate; this fix adds its
 * fluxes in pre_force; other fixes (fix bfb/exchange: q_gp) add theirs in post_force;
 * final_integrate advances Temp += dt (heatFlux + heatSource)/(m c_p) once.  So Temp is
 * integrated exactly once per step, by this fix; do not combine it with fix heat/gran, and
 * define one fix heat/gran/bfb (a second is an error).  The arguments are parsed by
 * bfb_heat_gran_args_parse (kernels/args/bfbFixArgs.h).
 *
 * 'every N': the fluxes are evaluated at the first step of a run and every N steps after
 * it, and held for the N steps that follow (their heat is integrated over N dt).
 * 'integration exact' (default) scales each pair's flux by phi(lambda N dt),
 * phi(x) = (1-e^-x)/x, lambda = H (1/C_i + 1/C_j): the exact exchange of an isolated pair
 * over the sub-cycle, so large N never overshoots; 'euler' is the plain explicit flux.
 *
 * 'pgp_table yes' (default): the lens integral comes from a table per size pair
 * (bfb_heat_pgp_table: within 1e-10 of the closed form relative to max(I, 1e-3 I(contact)),
 * checked when built; measured 1e-13 at the default lens and min_gap), built the first time
 * a size pair is met (at most 8 pairs; others, and size ratios whose kinks the table does
 * not resolve, use the closed form); 'no': the closed form for every pair.
 *
 * 'simd yes' (default): on CPUs with AVX2, the pairs between local atoms of one size class
 * are evaluated four at a time (bfbHeatPairs.h: bit-identical to 'simd no', tested).
 *
 * Pairs: the fix keeps its own list of the pairs within reach (contact, or the lens with
 * pgp; bfbPairList.h), rebuilt whenever LIGGGHTS rebuilds its neighbour lists and with the
 * same skin, so the granular pair style's contact distance stays as it is and its force
 * loop does not pay for the lens.  Ghost atoms are acquired out to the lens's reach (the
 * fix raises the ghost cut-off, as 'communicate single cutoff' would).  Each rank adds only
 * to its own atoms; a pair across ranks is evaluated on both, in the order of the atom IDs,
 * so the two fluxes are bit-identical and opposite, with newton on or off.
 *
 * Per-atom diagnostics (dump custom f_<name>), created only for the modes switched on:
 * q_pp, q_pgp, q_rad (W, the held values), nContacts (overlapping neighbours),
 * q_gp (W, 'q_gp yes': the heatFlux other fixes added in the step).
 * Global vector f_ID[1..4]: sums of q_pp, q_pgp, q_rad (W) over the group and the heat
 * content sum m c_p T (J). */
#ifndef BFB_FIX_HEAT_GRAN_BFB_H
#define BFB_FIX_HEAT_GRAN_BFB_H

#include "fix.h"

extern "C" {
#include "bfbFixArgs.h"
#include "bfbHeat.h"
#include "bfbHeatPairs.h"
#include "bfbPairList.h"
}

#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace LAMMPS_NS {

class FixHeatGranBfb : public Fix {
public:
    FixHeatGranBfb(class LAMMPS *lmp, int narg, char **arg);
    ~FixHeatGranBfb() override;
    int setmask() override;
    void post_create() override;
    void init() override;
    void initial_integrate(int vflag) override;
    void pre_force(int vflag) override;
    void final_integrate() override;
    double compute_vector(int n) override;

private:
    enum TenvMode { TENV_CONSTANT, TENV_ATOM, TENV_MEAN };

    class FixPropertyAtom *findOrAddProperty(const char *name, bool restart, bool ghost,
                                             bool reverse, double value);
    class FixPropertyAtom *requireProperty(const std::string &name, const char *keyword);
    void evaluate();
    void updatePointers();
    double environmentMeanTemperature();

    double initialTemperature_;
    bfb_heat_pair_model model_;
    bool conduction_, pgp_, radiation_, recordOther_;
    double gasConductivity_; // W/(m K), if not per atom
    std::string gasConductivityName_;
    double emissivity_;
    TenvMode tenvMode_;
    double tenv_; // K
    std::string tenvName_;
    int every_;
    double stiffnessReference_ = 0.0; // N/m; 0: q_pp with the contact radius as it is
    bigint nextEvaluation_;

    class Pair *pair_; // the granular pair style (required for the pair modes)
    class FixPropertyAtom *fixTemp_, *fixHeatFlux_, *fixHeatSource_;
    class FixPropertyAtom *fixQpp_, *fixQpgp_, *fixQrad_, *fixQgp_, *fixContacts_;
    class FixPropertyAtom *fixGasConductivity_, *fixTenv_;
    class FixPropertyGlobal *fixCapacity_, *fixConductivity_;
    std::vector<double> capacity_, conductivity_; // per type (index 1..ntypes)
    double *temp_, *heatFlux_, *heatSource_, *qpp_, *qpgp_, *qrad_, *qgp_, *contacts_;
    // Pair loop (bfbHeatPairs.h): 4 k_i k_j/(k_i+k_j) per type pair, two 32-byte records
    // per atom (local and ghost: position and temperature, repacked every evaluation;
    // radius, mass and type, repacked when LIGGGHTS re-neighbours), the sums of the local
    // atoms, and the lens tables per size pair (pgp_table yes).
    const bfb_heat_pgp_table *pgpTable(double ri, double rj);
    static const bfb_heat_pgp_table *pgpTableFor(void *self, double ri, double rj);
    bool usePgpTable_, simd_;
    bool heldFluxesBeforePostForce_; // a later fix reads heatFlux in post_force
    bool sumsPending_;               // this step's pair sums not yet written out (final_integrate does)
    void writeSums(int nlocal);      // accumulators to q_pp, q_pgp, nContacts, and zeroed
    // q_rad of this step's evaluation, if not yet computed: final_integrate computes it in
    // its own pass over the atoms (T is the evaluation's still), unless a post_force fix
    // reads the held fluxes first; environmentMean4_: T_env^4 for 'tenv mean', K^4
    bool radiationPending_;
    double environmentMean4_;
    void computeRadiation();
    // q_rad of one atom (W): the parameters as locals of the caller's loop (members would
    // be reloaded after every store to a double array, which might alias them)
    struct Radiation {
        bool mean;
        double emissivity, tenv, mean4; // -, K, K^4
        const double *tenvAtom;         // K, or null
        double flux(double radius, double temperature, int i) const
        {
            if (mean) {
                const double t2 = temperature * temperature;
                return emissivity * BFB_STEFAN_BOLTZMANN * 4.0 * M_PI * radius * radius * (mean4 - t2 * t2);
            }
            return bfb_heat_radiation_inline(emissivity, radius, temperature, tenvAtom ? tenvAtom[i] : tenv);
        }
    };
    Radiation radiation() const;
    // 1/(m c_p) of each local atom, 1/(J/K), for the pass that advances T (a product, not a
    // division per atom): recomputed at each re-neighbouring, when atoms change index (as
    // the pair records' are; masses are taken to change only then), and each run
    const double *inverseCapacities();
    std::vector<double> inverseCapacity_;
    bigint inverseCapacityBuilds_;
    int inverseCapacityAtoms_;
    std::vector<double> contactFactor_;
    bool reservePairBuffers(int n); // true if the buffers moved (their contents lost)
    double pairReach(double rmax) const; // m: the longest centre distance of a pair
    bfb_pair_list pairList_;
    bigint pairListBuilds_; // LIGGGHTS's neighbour build count when the list was built
    int packedLocal_, packedAll_; // atoms in the records then
    double radiusLo_, radiusHi_;  // m, smallest and largest radius in the records
    double uniformInvC_;          // K/J: the records' 1/(m c_p) if all equal, else 0
    double ghostCutoff_;    // m: the ghost cut-off this fix set, 0 if none
    double savedGhostCutoff_;
    bfb_heat_state *packedState_;
    bfb_heat_atom *packed_;
    bfb_heat_sums *accumulators_;
    int pairBufferSize_;
    std::vector<bfb_heat_pgp_table> pgpTables_;
    std::vector<std::pair<double, double>> pgpUntabulated_; // size pairs without a table
};

} // namespace LAMMPS_NS

#endif
