#include "fix_heat_gran_bfb.h"

#include "bfbStyleError.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_property_atom.h"
#include "fix_property_global.h"
#include "force.h"
#include "group.h"
#include "modify.h"
#include "neighbor.h"
#include "pair.h"
#include "update.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mpi.h>
#include <sstream>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {

// Every rank stops with the same message (arguments and settings).
[[noreturn]] void fail(LAMMPS *lmp, const std::string &what) { bfbFailAll(lmp, FLERR, "fix heat/gran/bfb: " + what); }

// This rank alone found the problem (its own atoms and ghosts, its memory).
[[noreturn]] void failHere(LAMMPS *lmp, const std::string &what)
{
    bfbFailOne(lmp, FLERR, "fix heat/gran/bfb: " + what);
}

} // namespace

FixHeatGranBfb::FixHeatGranBfb(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg), initialTemperature_(-1.0), conduction_(false), pgp_(false),
      radiation_(false), recordOther_(false), gasConductivity_(-1.0), emissivity_(0.7),
      tenvMode_(TENV_CONSTANT), tenv_(-1.0), every_(1), nextEvaluation_(-1), pair_(nullptr),
      fixTemp_(nullptr), fixHeatFlux_(nullptr), fixHeatSource_(nullptr), fixQpp_(nullptr),
      fixQpgp_(nullptr), fixQrad_(nullptr), fixQgp_(nullptr), fixContacts_(nullptr),
      fixGasConductivity_(nullptr), fixTenv_(nullptr), fixCapacity_(nullptr),
      fixConductivity_(nullptr), temp_(nullptr), heatFlux_(nullptr), heatSource_(nullptr),
      qpp_(nullptr), qpgp_(nullptr), qrad_(nullptr), qgp_(nullptr), contacts_(nullptr),
      usePgpTable_(true), simd_(true), heldFluxesBeforePostForce_(true), sumsPending_(false),
      radiationPending_(false), environmentMean4_(0.0), inverseCapacityBuilds_(-1), inverseCapacityAtoms_(-1),
      pairListBuilds_(-1), packedLocal_(-1), packedAll_(-1),
      radiusLo_(0.0), radiusHi_(0.0), uniformInvC_(0.0), ghostCutoff_(0.0),
      savedGhostCutoff_(0.0), packedState_(nullptr), packed_(nullptr), accumulators_(nullptr), pairBufferSize_(0)
{
    bfb_pair_list_init(&pairList_);
    if (!atom->radius_flag || !atom->rmass_flag)
        fail(lmp, "needs per-particle radius and mass (atom_style granular/sphere)");
    // Two would both integrate Temp and both add their fluxes to heatFlux.
    bfbRefuseSecondInstance(lmp, this, "it integrates the per-atom Temp; give one fix all the heat modes");
    bfb_heat_gran_args a;
    char message[BFB_ARGS_MESSAGE_SIZE];
    if (bfb_heat_gran_args_parse(narg - 3, arg + 3, &a, message, sizeof message)) bfbFailAll(lmp, FLERR, message);
    initialTemperature_ = a.initial_temperature;
    conduction_ = a.conduction;
    pgp_ = a.pgp;
    radiation_ = a.radiation;
    recordOther_ = a.record_gas_flux;
    usePgpTable_ = a.pgp_table;
    simd_ = a.simd;
    gasConductivity_ = a.gas_conductivity;
    gasConductivityName_ = a.gas_conductivity_atom;
    emissivity_ = a.emissivity;
    tenvMode_ = a.tenv_mode == BFB_ARGS_TENV_ATOM ? TENV_ATOM : a.tenv_mode == BFB_ARGS_TENV_MEAN ? TENV_MEAN : TENV_CONSTANT;
    tenv_ = a.tenv;
    tenvName_ = a.tenv_atom;
    every_ = a.every;
    stiffnessReference_ = a.stiffness_reference;
    model_.conduction = conduction_;
    model_.contact_mode =
        a.contact_radius == BFB_ARGS_CONTACT_RADIUS_LIGGGHTS ? BFB_HEAT_CONTACT_LIGGGHTS : BFB_HEAT_CONTACT_PAPER;
    model_.pgp = pgp_;
    model_.lens.lens = a.lens;
    model_.lens.min_gap = a.min_gap;
    model_.exact_pair = a.exact_pair;

    vector_flag = 1;
    size_vector = 4;
    global_freq = 1;
    extvector = 1;
}

FixHeatGranBfb::~FixHeatGranBfb()
{
    for (bfb_heat_pgp_table &t : pgpTables_) bfb_heat_pgp_table_free(&t);
    bfb_pair_list_free(&pairList_);
    if (ghostCutoff_ > 0.0 && comm->cutghostuser == ghostCutoff_) comm->cutghostuser = savedGhostCutoff_;
    std::free(packedState_);
    std::free(packed_);
    std::free(accumulators_);
}

bool FixHeatGranBfb::reservePairBuffers(int n)
{
    if (n <= pairBufferSize_) return false;
    const int size = n + n / 4 + 64; // room for atoms arriving later
    std::free(packedState_);
    std::free(packed_);
    std::free(accumulators_);
    packedState_ = nullptr;
    packed_ = nullptr;
    accumulators_ = nullptr;
    void *a = nullptr, *b = nullptr, *c = nullptr;
    if (posix_memalign(&a, 64, sizeof(bfb_heat_atom) * size) || posix_memalign(&b, 64, sizeof(bfb_heat_sums) * size)
        || posix_memalign(&c, 64, sizeof(bfb_heat_state) * size))
        failHere(lmp, "out of memory for the pair loop's buffers");
    packed_ = static_cast<bfb_heat_atom *>(a);
    accumulators_ = static_cast<bfb_heat_sums *>(b);
    packedState_ = static_cast<bfb_heat_state *>(c);
    // zero between evaluations: each one reads its sums out and zeroes them in one pass
    std::memset(static_cast<void *>(accumulators_), 0, sizeof(bfb_heat_sums) * size);
    pairBufferSize_ = size;
    return true;
}

const bfb_heat_pgp_table *FixHeatGranBfb::pgpTable(double ri, double rj)
{
    const double rb = std::fmax(ri, rj), rs = std::fmin(ri, rj);
    for (const bfb_heat_pgp_table &t : pgpTables_)
        if (t.ri == rb && t.rj == rs) return &t;
    for (const auto &p : pgpUntabulated_)
        if (p.first == rb && p.second == rs) return nullptr;
    bfb_heat_pgp_table t;
    if (pgpTables_.size() < 8 && bfb_heat_pgp_table_build(&t, rb, rs, &model_.lens, 1e-10)) {
        pgpTables_.push_back(t);
        return &pgpTables_.back();
    }
    pgpUntabulated_.emplace_back(rb, rs);
    return nullptr;
}

const bfb_heat_pgp_table *FixHeatGranBfb::pgpTableFor(void *self, double ri, double rj)
{
    return static_cast<FixHeatGranBfb *>(self)->pgpTable(ri, rj);
}

int FixHeatGranBfb::setmask() { return INITIAL_INTEGRATE | PRE_FORCE | FINAL_INTEGRATE; }

FixPropertyAtom *FixHeatGranBfb::findOrAddProperty(const char *name, bool restart, bool ghost,
                                                   bool reverse, double value)
{
    FixPropertyAtom *fix = static_cast<FixPropertyAtom *>(
        modify->find_fix_property(name, "property/atom", "scalar", 0, 0, style, false));
    if (fix) return fix;
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.17g", value);
    const char *words[9] = {name, "all", "property/atom", name, "scalar", restart ? "yes" : "no",
                            ghost ? "yes" : "no", reverse ? "yes" : "no", buffer};
    return modify->add_fix_property_atom(9, const_cast<char **>(words), style);
}

void FixHeatGranBfb::post_create()
{
    // LIGGGHTS's names and communication flags (as transportequation/scalar creates them):
    // Temp to ghosts, heatFlux reverse-communicated, heatSource to ghosts.
    fixTemp_ = findOrAddProperty("Temp", true, true, false, initialTemperature_);
    fixHeatFlux_ = findOrAddProperty("heatFlux", true, false, true, 0.0);
    fixHeatSource_ = findOrAddProperty("heatSource", true, true, false, 0.0);
    // Diagnostics and held fluxes only for the modes that are on; all migrate with their
    // atoms.  None is reverse-communicated: each rank sums the pairs of its own atoms.
    if (conduction_) fixQpp_ = findOrAddProperty("q_pp", false, false, false, 0.0);
    if (pgp_) fixQpgp_ = findOrAddProperty("q_pgp", false, false, false, 0.0);
    if (conduction_ || pgp_) fixContacts_ = findOrAddProperty("nContacts", false, false, false, 0.0);
    if (radiation_) fixQrad_ = findOrAddProperty("q_rad", false, false, false, 0.0);
    if (recordOther_) fixQgp_ = findOrAddProperty("q_gp", false, false, false, 0.0);
}

double FixHeatGranBfb::pairReach(double rmax) const
{
    // the lens's end for two particles of the largest radius, or contact
    return pgp_ ? bfb_heat_pgp_range(rmax, rmax, &model_.lens) : 2.0 * rmax;
}

FixPropertyAtom *FixHeatGranBfb::requireProperty(const std::string &name, const char *keyword)
{
    FixPropertyAtom *fix = static_cast<FixPropertyAtom *>(
        modify->find_fix_property(name.c_str(), "property/atom", "scalar", 0, 0, style, false));
    if (!fix)
        fail(lmp, std::string("keyword '") + keyword + " atom " + name + "': no 'fix " + name + " all property/atom "
                        + name + " scalar ...' is defined (the coupling defines and fills it)");
    if (fix->comm_forward <= 0)
        fail(lmp, std::string("keyword '") + keyword + " atom " + name + "': the property/atom must be "
                        + "communicated to ghost atoms (its 7th argument 'yes')");
    return fix;
}

void FixHeatGranBfb::init()
{
    if (modify->find_fix_scalar_transport_equation("heattransfer"))
        fail(lmp, "cannot run with fix heat/gran or heat/gran/conduction (their transportequation/scalar "
                    "integrates Temp too); use 'conduction yes contact_radius liggghts' instead");
    fixTemp_ = requireProperty("Temp", "initial_temperature");
    fixHeatFlux_ = static_cast<FixPropertyAtom *>(
        modify->find_fix_property("heatFlux", "property/atom", "scalar", 0, 0, style, false));
    fixHeatSource_ = static_cast<FixPropertyAtom *>(
        modify->find_fix_property("heatSource", "property/atom", "scalar", 0, 0, style, false));
    if (!fixHeatFlux_ || !fixHeatSource_) fail(lmp, "the property/atom heatFlux or heatSource was deleted");

    const int ntypes = atom->ntypes;
    fixCapacity_ = static_cast<FixPropertyGlobal *>(
        modify->find_fix_property("thermalCapacity", "property/global", "peratomtype", ntypes, 0, style, false));
    if (!fixCapacity_)
        fail(lmp, "needs 'fix ID all property/global thermalCapacity peratomtype <c_p, J/(kg K), per type>'");
    capacity_.assign(ntypes + 1, 0.0);
    for (int t = 1; t <= ntypes; ++t) {
        capacity_[t] = fixCapacity_->compute_vector(t - 1);
        if (!(capacity_[t] > 0.0) || !std::isfinite(capacity_[t])) {
            std::ostringstream msg;
            msg << "property/global 'thermalCapacity' must be > 0 for every atom type; type " << t << " has " << capacity_[t];
            fail(lmp, msg.str());
        }
    }
    conductivity_.assign(ntypes + 1, 0.0);
    contactFactor_.assign((ntypes + 1) * (ntypes + 1), 0.0);
    if (conduction_) {
        fixConductivity_ = static_cast<FixPropertyGlobal *>(modify->find_fix_property(
            "thermalConductivity", "property/global", "peratomtype", ntypes, 0, style, false));
        if (!fixConductivity_)
            fail(lmp, "keyword 'conduction yes' needs 'fix ID all property/global thermalConductivity peratomtype "
                        "<k_p, W/(m K), per type>'");
        for (int t = 1; t <= ntypes; ++t) {
            conductivity_[t] = fixConductivity_->compute_vector(t - 1);
            if (!(conductivity_[t] >= 0.0) || !std::isfinite(conductivity_[t])) {
                std::ostringstream msg;
                msg << "property/global 'thermalConductivity' (keyword 'conduction') must be >= 0; type " << t
                    << " has " << conductivity_[t];
                fail(lmp, msg.str());
            }
        }
        // 'stiffness_reference': H_pp is linear in R_c, so the contact radius of the
        // reference stiffness is the conductance factor times (k_n/k_ref)^(1/2), per type
        // pair with the k_n that fix contact/lsd set (bfb_heat_stiffness_correction).
        FixPropertyGlobal *kn = nullptr;
        if (stiffnessReference_ > 0.0) {
            kn = static_cast<FixPropertyGlobal *>(
                modify->find_fix_property("kn", "property/global", "peratomtypepair", ntypes, ntypes, style, false));
            if (!kn)
                fail(lmp, "keyword 'stiffness_reference' needs the contact's stiffness k_n per type pair "
                          "(property/global kn peratomtypepair, as fix contact/lsd sets it)");
        }
        for (int a = 1; a <= ntypes; ++a)
            for (int b = 1; b <= ntypes; ++b) {
                const double correction =
                    kn ? bfb_heat_stiffness_correction(kn->compute_array(a - 1, b - 1), stiffnessReference_) : 1.0;
                contactFactor_[a * (ntypes + 1) + b] =
                    bfb_heat_contact_factor(conductivity_[a], conductivity_[b]) * correction;
            }
    }
    fixGasConductivity_ = gasConductivityName_.empty() ? nullptr : requireProperty(gasConductivityName_, "gas_conductivity");
    fixTenv_ = tenvMode_ == TENV_ATOM ? requireProperty(tenvName_, "tenv") : nullptr;

    pair_ = nullptr;
    if (conduction_ || pgp_) {
        pair_ = force->pair_match("gran", 0);
        if (!pair_) fail(lmp, "keywords 'conduction'/'pgp' need a granular pair style (pair_style gran ...)");
    }
    if (pair_) {
        // Ghost atoms out to the longest pair plus the skin, as for LIGGGHTS's own lists
        // (the lens reaches beyond the contact distance the pair style acquires ghosts for).
        double rLocal = 0.0, rmax = 0.0;
        for (int k = 0; k < atom->nlocal; ++k) rLocal = std::fmax(rLocal, atom->radius[k]);
        MPI_Allreduce(&rLocal, &rmax, 1, MPI_DOUBLE, MPI_MAX, world);
        const double needed = pairReach(rmax) + neighbor->skin;
        if (ghostCutoff_ == 0.0 || comm->cutghostuser != ghostCutoff_) savedGhostCutoff_ = comm->cutghostuser;
        ghostCutoff_ = std::fmax(savedGhostCutoff_, needed);
        comm->cutghostuser = ghostCutoff_;
    }
    pairListBuilds_ = -1; // a new run: records and list afresh
    inverseCapacityBuilds_ = -1;
    if (sumsPending_) { // a run stopped between pre_force and final_integrate
        updatePointers();
        writeSums(atom->nlocal);
    }
    if (radiationPending_) computeRadiation();
    // Each run starts with a fresh evaluation; 'every' counts from there.
    nextEvaluation_ = -1;
    // fix bfb/exchange (heat yes) reads heatFlux in post_force as the other heat flows
    heldFluxesBeforePostForce_ = false;
    for (int f = 0; f < modify->nfix; ++f)
        if (!std::strncmp(modify->fix[f]->style, "bfb/exchange", 12)) heldFluxesBeforePostForce_ = true;
}

void FixHeatGranBfb::updatePointers()
{
    // property/atom storage moves when atoms are added: refresh every step.
    temp_ = fixTemp_->vector_atom;
    heatFlux_ = fixHeatFlux_->vector_atom;
    heatSource_ = fixHeatSource_->vector_atom;
    qpp_ = fixQpp_ ? fixQpp_->vector_atom : nullptr;
    qpgp_ = fixQpgp_ ? fixQpgp_->vector_atom : nullptr;
    qrad_ = fixQrad_ ? fixQrad_->vector_atom : nullptr;
    qgp_ = fixQgp_ ? fixQgp_->vector_atom : nullptr;
    contacts_ = fixContacts_ ? fixContacts_->vector_atom : nullptr;
}

void FixHeatGranBfb::initial_integrate(int)
{
    // LIGGGHTS's convention (transportequation/scalar): heatFlux is rebuilt every step by
    // the fixes that contribute to it; heatSource is persistent.
    updatePointers();
    const int nlocal = atom->nlocal;
    for (int i = 0; i < nlocal; ++i) heatFlux_[i] = 0.0;
}

double FixHeatGranBfb::environmentMeanTemperature()
{
    // Area-weighted mean of T^4 over the group: the bed radiating to itself, so that
    // sum q_rad = 0 (an adiabatic enclosure).  Returns the fourth power, K^4.
    const int *mask = atom->mask;
    double local[2] = {0.0, 0.0}, global[2];
    for (int i = 0; i < atom->nlocal; ++i) {
        if (!(mask[i] & groupbit)) continue;
        const double r = atom->radius[i], t2 = temp_[i] * temp_[i];
        local[0] += r * r * t2 * t2;
        local[1] += r * r;
    }
    MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_SUM, world);
    return global[1] > 0.0 ? global[0] / global[1] : 0.0;
}

void FixHeatGranBfb::evaluate()
{
    const double h = every_ * update->dt; // the fluxes are held for N steps
    const int nlocal = atom->nlocal;
    const int *mask = atom->mask, *type = atom->type;
    const int *tag = atom->tag;
    const double *radius = atom->radius, *rmass = atom->rmass;

    if (pair_) {
        fixTemp_->do_forward_comm();
        if (fixGasConductivity_) fixGasConductivity_->do_forward_comm();
        updatePointers();
        const double *kgAtom = fixGasConductivity_ ? fixGasConductivity_->vector_atom : nullptr;
        const int nall = nlocal + atom->nghost;
        double **x = atom->x;
        const bool moved = reservePairBuffers(nall > 0 ? nall : 1);
        bfb_heat_atom *const a = packed_;
        bfb_heat_state *const xT = packedState_;
        // Between two neighbour-list builds LIGGGHTS keeps the same atoms at the same indices
        // (ghosts included; it sends ghosts' radius and mass only when it rebuilds): then
        // only the positions and temperatures are repacked.  The list holds as long as
        // LIGGGHTS's lists do (the same skin): it is rebuilt with them.
        const bool rebuild = moved || neighbor->ncalls != pairListBuilds_ || nlocal != packedLocal_ || nall != packedAll_;
        if (rebuild) {
            const bool all = igroup == 0;
            double rLo = HUGE_VAL, rHi = 0.0, cLo = HUGE_VAL, cHi = 0.0;
            for (int k = 0; k < nall; ++k) {
                const double invC = 1.0 / (rmass[k] * capacity_[type[k]]); // 1/(m c_p), 1/(J/K)
                a[k].r = radius[k];
                a[k].inv_c = invC;
                a[k].type = (all || (mask[k] & groupbit)) ? type[k] : -1;
                a[k].tag = tag[k];
                a[k].unused = 0.0;
                rLo = radius[k] < rLo ? radius[k] : rLo; // not std::fmin: a library call per atom
                rHi = radius[k] > rHi ? radius[k] : rHi;
                cLo = invC < cLo ? invC : cLo;
                cHi = invC > cHi ? invC : cHi;
            }
            radiusLo_ = rLo;
            radiusHi_ = rHi;
            uniformInvC_ = nall > 0 && cLo == cHi ? cHi : 0.0;
        }
        // LIGGGHTS allocates x as one block of 3 per atom (memory->grow)
        const double *const position = nall > 0 ? x[0] : nullptr;
        const double *const temp = temp_;
        for (int k = 0; k < nall; ++k) {
            xT[k].x = position[3 * k];
            xT[k].y = position[3 * k + 1];
            xT[k].z = position[3 * k + 2];
            xT[k].T = temp[k];
        }
        if (rebuild) {
            if (atom->nghost > 0 && pairReach(radiusHi_) + neighbor->skin > comm->cutghostuser * (1.0 + 1e-12)) {
                std::ostringstream msg;
                msg << "particles of radius " << radiusHi_ << " m need ghost atoms out to "
                    << pairReach(radiusHi_) + neighbor->skin << " m, more than the " << comm->cutghostuser
                    << " m set at the start of the run (set 'communicate single cutoff' to at least that)";
                failHere(lmp, msg.str());
            }
            if (bfb_pair_list_build(&pairList_, &xT[0].x, 4, &a[0].r, 4, nlocal, nall,
                                    pgp_ ? 2.0 * model_.lens.lens : 0.0, neighbor->skin))
                failHere(lmp, "out of memory for the list of pairs");
            pairListBuilds_ = neighbor->ncalls;
            packedLocal_ = nlocal;
            packedAll_ = nall;
        }
        const double rLo = radiusLo_, rHi = radiusHi_;
        bfb_heat_pairs_model m;
        m.conduction = conduction_;
        m.pgp = pgp_;
        m.exact = model_.exact_pair;
        m.contact_mode = model_.contact_mode;
        m.contact_factor = contactFactor_.data();
        m.ntypes1 = atom->ntypes + 1;
        m.lens = model_.lens;
        m.h = h;
        m.group_only = igroup != 0;
        // one size class: its table; several: looked up per size pair
        m.table = pgp_ && usePgpTable_ && nall > 0 && rLo == rHi ? pgpTable(rHi, rHi) : nullptr;
        m.lookup = pgp_ && usePgpTable_ && !m.table && rLo != rHi ? &FixHeatGranBfb::pgpTableFor : nullptr;
        m.lookup_context = this;
        m.kg = gasConductivity_;
        m.uniform_r = nall > 0 && rLo == rHi ? rHi : 0.0;
        m.uniform_inv_c = uniformInvC_;
        m.simd = simd_;
        const bfb_heat_particles particles = {xT, a, kgAtom};
        const bfb_pair_list &list = pairList_;
        bfb_heat_pairs_sum(&m, &particles, list.pairs, list.n_local_pairs, 0, accumulators_);
        bfb_heat_pairs_sum(&m, &particles, list.pairs + list.n_local_pairs, list.n_pairs - list.n_local_pairs, 1,
                           accumulators_);
        // The sums go to q_pp, q_pgp and nContacts in final_integrate's pass over the atoms,
        // one pass fewer; unless a post_force fix reads the held fluxes before it.
        sumsPending_ = true;
        if (heldFluxesBeforePostForce_) writeSums(nlocal);
    }
    if (radiation_) {
        // T_env^4 of 'tenv mean' from the T of this evaluation
        if (tenvMode_ == TENV_MEAN) environmentMean4_ = environmentMeanTemperature();
        radiationPending_ = true;
        if (heldFluxesBeforePostForce_) computeRadiation();
    }
}

const double *FixHeatGranBfb::inverseCapacities()
{
    const int nlocal = atom->nlocal;
    if (neighbor->ncalls == inverseCapacityBuilds_ && nlocal == inverseCapacityAtoms_) return inverseCapacity_.data();
    if ((int)inverseCapacity_.size() < nlocal) inverseCapacity_.resize(nlocal);
    const double *const rmass = atom->rmass, *const capacity = capacity_.data();
    const int *const type = atom->type;
    double *const inverse = inverseCapacity_.data();
    for (int i = 0; i < nlocal; ++i) inverse[i] = 1.0 / (rmass[i] * capacity[type[i]]); // as the pair records'
    inverseCapacityBuilds_ = neighbor->ncalls;
    inverseCapacityAtoms_ = nlocal;
    return inverse;
}

FixHeatGranBfb::Radiation FixHeatGranBfb::radiation() const
{
    return Radiation{tenvMode_ == TENV_MEAN, emissivity_, tenv_, environmentMean4_,
                     fixTenv_ ? fixTenv_->vector_atom : nullptr};
}

void FixHeatGranBfb::computeRadiation()
{
    updatePointers();
    const int nlocal = atom->nlocal;
    const int *const mask = atom->mask;
    const double *const radius = atom->radius, *const temp = temp_;
    double *const qrad = qrad_;
    const Radiation rad = radiation();
    const int bit = groupbit;
    for (int i = 0; i < nlocal; ++i) qrad[i] = (mask[i] & bit) ? rad.flux(radius[i], temp[i], i) : 0.0;
    radiationPending_ = false;
}

void FixHeatGranBfb::writeSums(int nlocal)
{
    bfb_heat_sums *const acc = accumulators_;
    double *const qpp = qpp_, *const qpgp = qpgp_, *const contacts = contacts_;
    for (int k = 0; k < nlocal; ++k) {
        if (qpp) qpp[k] = acc[k].pp;
        if (qpgp) qpgp[k] = acc[k].pgp;
        contacts[k] = acc[k].contacts;
        acc[k] = bfb_heat_sums{0.0, 0.0, 0.0, 0.0}; // for the next evaluation (only local atoms' are added to)
    }
    sumsPending_ = false;
}

void FixHeatGranBfb::pre_force(int)
{
    const bigint step = update->ntimestep;
    if (nextEvaluation_ < 0 || step >= nextEvaluation_) {
        evaluate();
        nextEvaluation_ = step + every_;
    }
    // The held fluxes enter heatFlux before the post_force fixes when one of them reads
    // it (the exchange fix's exact step takes heatFlux as q_other); else final_integrate
    // adds them in its own pass, and this pass is saved.
    if (!heldFluxesBeforePostForce_) return;
    updatePointers();
    const int nlocal = atom->nlocal;
    const int *mask = atom->mask;
    double *const heatFlux = heatFlux_;
    const double *const qpp = qpp_, *const qpgp = qpgp_, *const qrad = qrad_;
    const int bit = groupbit;
    for (int i = 0; i < nlocal; ++i) {
        if (!(mask[i] & bit)) continue;
        double q = 0.0;
        if (qpp) q += qpp[i];
        if (qpgp) q += qpgp[i];
        if (qrad) q += qrad[i];
        heatFlux[i] += q;
    }
}

void FixHeatGranBfb::final_integrate()
{
    // Eq. (8): m c_p dT/dt = q_gp + q_pp + q_pgp + q_rad (+ heatSource), one explicit step;
    // q_gp arrives through heatFlux from fix bfb/exchange, already made exact for the step.
    // heatFlux holds the total at the end of the step either way (dump custom f_heatFlux).
    updatePointers();
    const double dt = update->dt;
    const int nlocal = atom->nlocal;
    const int *mask = atom->mask;
    const double *const inverseCapacity = inverseCapacities();
    double *const temp = temp_, *const qgp = qgp_, *const heatFlux = heatFlux_;
    const double *const heatSource = heatSource_;
    double *const qpp = qpp_, *const qpgp = qpgp_, *const contacts = contacts_;
    const double *const qrad = qrad_;
    const int bit = groupbit;
    const bool added = heldFluxesBeforePostForce_;
    const bool needOwn = !added || qgp; // the held fluxes are read only if not yet in heatFlux, or for q_gp
    // this step's pair sums, if still in the accumulators: written out in this pass
    bfb_heat_sums *const pending = sumsPending_ ? accumulators_ : nullptr;
    sumsPending_ = false;
    // and its q_rad, if not yet computed: here, from the same T (one pass fewer)
    const bool radiationNow = radiationPending_;
    radiationPending_ = false;
    const double *const radius = atom->radius;
    double *const qradOut = radiationNow ? qrad_ : nullptr;
    const Radiation rad = radiation();
    for (int i = 0; i < nlocal; ++i) {
        if (pending) {
            if (qpp) qpp[i] = pending[i].pp;
            if (qpgp) qpgp[i] = pending[i].pgp;
            contacts[i] = pending[i].contacts;
            pending[i] = bfb_heat_sums{0.0, 0.0, 0.0, 0.0}; // for the next evaluation
        }
        if (!(mask[i] & bit)) {
            if (qradOut) qradOut[i] = 0.0;
            continue;
        }
        if (qradOut) qradOut[i] = rad.flux(radius[i], temp[i], i);
        double own = 0.0;
        if (needOwn) {
            if (qpp) own += qpp[i];
            if (qpgp) own += qpgp[i];
            if (qrad) own += qrad[i];
        }
        const double total = added ? heatFlux[i] : heatFlux[i] + own; // W
        if (qgp) qgp[i] = total - own;
        heatFlux[i] = total;
        temp[i] = bfb_heat_advance(temp[i], total + heatSource[i], inverseCapacity[i], dt);
    }
}

double FixHeatGranBfb::compute_vector(int n)
{
    // 0..2: sums of the held q_pp, q_pgp, q_rad (W); 3: sum of m c_p T (J).
    updatePointers();
    const int *mask = atom->mask, *type = atom->type;
    double local = 0.0, global = 0.0;
    const double *q = n == 0 ? qpp_ : n == 1 ? qpgp_ : n == 2 ? qrad_ : nullptr;
    for (int i = 0; i < atom->nlocal; ++i) {
        if (!(mask[i] & groupbit)) continue;
        if (n == 3) local += atom->rmass[i] * capacity_[type[i]] * temp_[i];
        else if (q) local += q[i];
    }
    MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_SUM, world);
    return global;
}
