#include "fix_heat_gran_bfb.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_property_atom.h"
#include "fix_property_global.h"
#include "force.h"
#include "group.h"
#include "modify.h"
#include "neigh_list.h"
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

const char *const kAllowed =
    "initial_temperature conduction contact_radius pgp gas_conductivity lens min_gap "
    "radiation emissivity tenv every integration q_gp pgp_table";

[[noreturn]] void fail(Error *error, const std::string &what)
{
    error->all(FLERR, ("fix heat/gran/bfb: " + what).c_str());
    std::abort(); // error->all does not return
}

double number(Error *error, const char *value, const char *key, double lo, double hi, bool loOpen)
{
    char *end = nullptr;
    const double x = std::strtod(value, &end);
    const bool bad = end == value || *end != '\0' || !std::isfinite(x) || x < lo || x > hi || (loOpen && x == lo);
    if (bad) {
        std::ostringstream msg;
        msg << "keyword '" << key << "' needs a number in " << (loOpen ? "(" : "[") << lo << ", " << hi
            << "], got '" << value << "'";
        fail(error, msg.str());
    }
    return x;
}

bool yesNo(Error *error, const char *value, const char *key)
{
    if (!std::strcmp(value, "yes")) return true;
    if (!std::strcmp(value, "no")) return false;
    fail(error, std::string("keyword '") + key + "' needs 'yes' or 'no', got '" + value + "'");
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
      usePgpTable_(true), heldFluxesBeforePostForce_(true), packed_(nullptr), accumulators_(nullptr),
      pairBufferSize_(0)
{
    if (!atom->radius_flag || !atom->rmass_flag)
        fail(error, "needs per-particle radius and mass (atom_style granular/sphere)");
    model_.conduction = 0;
    model_.contact_mode = BFB_HEAT_CONTACT_PAPER;
    model_.pgp = 0;
    model_.lens.lens = 0.2;     // paper: gas layer of 0.2 d_p (its ref. [35])
    model_.lens.min_gap = 1e-4; // minimum conduction distance / d_p
    model_.exact_pair = 1;

    // Mode parameters given while the mode is off are errors: they would silently do nothing.
    bool contactRadiusGiven = false, gasGiven = false, lensGiven = false, emissivityGiven = false,
         tenvGiven = false;
    int i = 3;
    auto need = [&](int n, const char *key) {
        if (i + n >= narg)
            fail(error, std::string("keyword '") + key + "' needs " + std::to_string(n) + " value(s)");
    };
    while (i < narg) {
        const char *key = arg[i];
        if (!std::strcmp(key, "initial_temperature")) {
            need(1, key); initialTemperature_ = number(error, arg[i + 1], key, 0.0, HUGE_VAL, true); i += 2;
        } else if (!std::strcmp(key, "conduction")) {
            need(1, key); conduction_ = yesNo(error, arg[i + 1], key); i += 2;
        } else if (!std::strcmp(key, "contact_radius")) {
            need(1, key);
            if (!std::strcmp(arg[i + 1], "paper")) model_.contact_mode = BFB_HEAT_CONTACT_PAPER;
            else if (!std::strcmp(arg[i + 1], "liggghts")) model_.contact_mode = BFB_HEAT_CONTACT_LIGGGHTS;
            else fail(error, std::string("keyword 'contact_radius' needs 'paper' or 'liggghts', got '") + arg[i + 1] + "'");
            contactRadiusGiven = true; i += 2;
        } else if (!std::strcmp(key, "pgp")) {
            need(1, key); pgp_ = yesNo(error, arg[i + 1], key); i += 2;
        } else if (!std::strcmp(key, "gas_conductivity")) {
            need(1, key);
            if (!std::strcmp(arg[i + 1], "atom")) {
                need(2, key); gasConductivityName_ = arg[i + 2]; i += 3;
            } else {
                gasConductivity_ = number(error, arg[i + 1], key, 0.0, HUGE_VAL, false); i += 2;
            }
            gasGiven = true;
        } else if (!std::strcmp(key, "lens")) {
            need(1, key); model_.lens.lens = number(error, arg[i + 1], key, 0.0, 10.0, true); lensGiven = true; i += 2;
        } else if (!std::strcmp(key, "min_gap")) {
            need(1, key); model_.lens.min_gap = number(error, arg[i + 1], key, 0.0, 1.0, true); lensGiven = true; i += 2;
        } else if (!std::strcmp(key, "radiation")) {
            need(1, key); radiation_ = yesNo(error, arg[i + 1], key); i += 2;
        } else if (!std::strcmp(key, "emissivity")) {
            need(1, key); emissivity_ = number(error, arg[i + 1], key, 0.0, 1.0, false); emissivityGiven = true; i += 2;
        } else if (!std::strcmp(key, "tenv")) {
            need(1, key);
            if (!std::strcmp(arg[i + 1], "atom")) {
                need(2, key); tenvMode_ = TENV_ATOM; tenvName_ = arg[i + 2]; i += 3;
            } else if (!std::strcmp(arg[i + 1], "mean")) {
                tenvMode_ = TENV_MEAN; i += 2;
            } else {
                tenvMode_ = TENV_CONSTANT; tenv_ = number(error, arg[i + 1], key, 0.0, HUGE_VAL, false); i += 2;
            }
            tenvGiven = true;
        } else if (!std::strcmp(key, "every")) {
            need(1, key);
            char *end = nullptr;
            const long n = std::strtol(arg[i + 1], &end, 10);
            if (end == arg[i + 1] || *end != '\0' || n < 1 || n > 1000000000L)
                fail(error, std::string("keyword 'every' needs a whole number >= 1, got '") + arg[i + 1] + "'");
            every_ = static_cast<int>(n); i += 2;
        } else if (!std::strcmp(key, "integration")) {
            need(1, key);
            if (!std::strcmp(arg[i + 1], "exact")) model_.exact_pair = 1;
            else if (!std::strcmp(arg[i + 1], "euler")) model_.exact_pair = 0;
            else fail(error, std::string("keyword 'integration' needs 'exact' or 'euler', got '") + arg[i + 1] + "'");
            i += 2;
        } else if (!std::strcmp(key, "pgp_table")) {
            need(1, key); usePgpTable_ = yesNo(error, arg[i + 1], key); i += 2;
        } else if (!std::strcmp(key, "q_gp")) {
            need(1, key); recordOther_ = yesNo(error, arg[i + 1], key); i += 2;
        } else {
            fail(error, std::string("unknown keyword '") + key + "'; allowed: " + kAllowed);
        }
    }
    if (initialTemperature_ < 0.0) fail(error, "keyword 'initial_temperature' (K) is required");
    if (contactRadiusGiven && !conduction_) fail(error, "keyword 'contact_radius' needs 'conduction yes'");
    if ((gasGiven || lensGiven) && !pgp_) fail(error, "keywords 'gas_conductivity', 'lens', 'min_gap' need 'pgp yes'");
    if (pgp_ && !gasGiven) fail(error, "'pgp yes' needs keyword 'gas_conductivity' (W/(m K), or 'atom <property/atom>')");
    if ((emissivityGiven || tenvGiven) && !radiation_) fail(error, "keywords 'emissivity', 'tenv' need 'radiation yes'");
    if (radiation_ && !tenvGiven) fail(error, "'radiation yes' needs keyword 'tenv' (K, 'atom <property/atom>' or 'mean')");
    model_.conduction = conduction_;
    model_.pgp = pgp_;

    vector_flag = 1;
    size_vector = 4;
    global_freq = 1;
    extvector = 1;
}

FixHeatGranBfb::~FixHeatGranBfb()
{
    for (bfb_heat_pgp_table &t : pgpTables_) bfb_heat_pgp_table_free(&t);
    std::free(packed_);
    std::free(accumulators_);
}

void FixHeatGranBfb::reservePairBuffers(int n)
{
    if (n <= pairBufferSize_) return;
    const int size = n + n / 4 + 64; // room for atoms arriving later
    std::free(packed_);
    std::free(accumulators_);
    packed_ = nullptr;
    accumulators_ = nullptr;
    void *a = nullptr, *b = nullptr;
    if (posix_memalign(&a, 64, sizeof(HeatAtom) * size) || posix_memalign(&b, 64, sizeof(HeatAccumulator) * size))
        fail(error, "out of memory for the pair loop's buffers");
    packed_ = static_cast<HeatAtom *>(a);
    accumulators_ = static_cast<HeatAccumulator *>(b);
    pairBufferSize_ = size;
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
    // Diagnostics and held fluxes only for the modes that are on.  Pairwise ones are
    // reverse-communicated (newton on); all migrate with their atoms.
    if (conduction_) fixQpp_ = findOrAddProperty("q_pp", false, false, true, 0.0);
    if (pgp_) fixQpgp_ = findOrAddProperty("q_pgp", false, false, true, 0.0);
    if (conduction_ || pgp_) fixContacts_ = findOrAddProperty("nContacts", false, false, true, 0.0);
    if (radiation_) fixQrad_ = findOrAddProperty("q_rad", false, false, false, 0.0);
    if (recordOther_) fixQgp_ = findOrAddProperty("q_gp", false, false, false, 0.0);

    if (pgp_) {
        // The lens reaches centre distances up to r_b (1 + 2 lens) + r_s: widen the granular
        // neighbour list by LIGGGHTS's contact distance factor (as its capillary cohesion
        // models do), from the radius range present now (1 + 2 lens if there are no atoms).
        double rLo = HUGE_VAL, rHi = 0.0, g[2];
        for (int k = 0; k < atom->nlocal; ++k) {
            rLo = std::fmin(rLo, atom->radius[k]);
            rHi = std::fmax(rHi, atom->radius[k]);
        }
        MPI_Allreduce(&rLo, &g[0], 1, MPI_DOUBLE, MPI_MIN, world);
        MPI_Allreduce(&rHi, &g[1], 1, MPI_DOUBLE, MPI_MAX, world);
        const double factor = g[1] > 0.0 ? bfb_heat_pgp_range(g[1], g[0], &model_.lens) / (g[0] + g[1])
                                         : 1.0 + 2.0 * model_.lens.lens;
        neighbor->register_contact_dist_factor(factor * (1.0 + 1e-12));
    }
}

FixPropertyAtom *FixHeatGranBfb::requireProperty(const std::string &name, const char *keyword)
{
    FixPropertyAtom *fix = static_cast<FixPropertyAtom *>(
        modify->find_fix_property(name.c_str(), "property/atom", "scalar", 0, 0, style, false));
    if (!fix)
        fail(error, std::string("keyword '") + keyword + " atom " + name + "': no 'fix " + name + " all property/atom "
                        + name + " scalar ...' is defined (the coupling defines and fills it)");
    if (fix->comm_forward <= 0)
        fail(error, std::string("keyword '") + keyword + " atom " + name + "': the property/atom must be "
                        + "communicated to ghost atoms (its 7th argument 'yes')");
    return fix;
}

void FixHeatGranBfb::init()
{
    if (modify->n_fixes_style(style) > 1) fail(error, "define at most one fix heat/gran/bfb");
    if (modify->find_fix_scalar_transport_equation("heattransfer"))
        fail(error, "cannot run with fix heat/gran or heat/gran/conduction (their transportequation/scalar "
                    "integrates Temp too); use 'conduction yes contact_radius liggghts' instead");
    fixTemp_ = requireProperty("Temp", "initial_temperature");
    fixHeatFlux_ = static_cast<FixPropertyAtom *>(
        modify->find_fix_property("heatFlux", "property/atom", "scalar", 0, 0, style, false));
    fixHeatSource_ = static_cast<FixPropertyAtom *>(
        modify->find_fix_property("heatSource", "property/atom", "scalar", 0, 0, style, false));
    if (!fixHeatFlux_ || !fixHeatSource_) fail(error, "the property/atom heatFlux or heatSource was deleted");

    const int ntypes = atom->ntypes;
    fixCapacity_ = static_cast<FixPropertyGlobal *>(
        modify->find_fix_property("thermalCapacity", "property/global", "peratomtype", ntypes, 0, style, false));
    if (!fixCapacity_)
        fail(error, "needs 'fix ID all property/global thermalCapacity peratomtype <c_p, J/(kg K), per type>'");
    capacity_.assign(ntypes + 1, 0.0);
    for (int t = 1; t <= ntypes; ++t) {
        capacity_[t] = fixCapacity_->compute_vector(t - 1);
        if (!(capacity_[t] > 0.0) || !std::isfinite(capacity_[t])) {
            std::ostringstream msg;
            msg << "property/global 'thermalCapacity' must be > 0 for every atom type; type " << t << " has " << capacity_[t];
            fail(error, msg.str());
        }
    }
    conductivity_.assign(ntypes + 1, 0.0);
    contactFactor_.assign((ntypes + 1) * (ntypes + 1), 0.0);
    if (conduction_) {
        fixConductivity_ = static_cast<FixPropertyGlobal *>(modify->find_fix_property(
            "thermalConductivity", "property/global", "peratomtype", ntypes, 0, style, false));
        if (!fixConductivity_)
            fail(error, "keyword 'conduction yes' needs 'fix ID all property/global thermalConductivity peratomtype "
                        "<k_p, W/(m K), per type>'");
        for (int t = 1; t <= ntypes; ++t) {
            conductivity_[t] = fixConductivity_->compute_vector(t - 1);
            if (!(conductivity_[t] >= 0.0) || !std::isfinite(conductivity_[t])) {
                std::ostringstream msg;
                msg << "property/global 'thermalConductivity' (keyword 'conduction') must be >= 0; type " << t
                    << " has " << conductivity_[t];
                fail(error, msg.str());
            }
        }
        for (int a = 1; a <= ntypes; ++a)
            for (int b = 1; b <= ntypes; ++b)
                contactFactor_[a * (ntypes + 1) + b] = bfb_heat_contact_factor(conductivity_[a], conductivity_[b]);
    }
    fixGasConductivity_ = gasConductivityName_.empty() ? nullptr : requireProperty(gasConductivityName_, "gas_conductivity");
    fixTenv_ = tenvMode_ == TENV_ATOM ? requireProperty(tenvName_, "tenv") : nullptr;

    pair_ = nullptr;
    if (conduction_ || pgp_) {
        pair_ = force->pair_match("gran", 0);
        if (!pair_) fail(error, "keywords 'conduction'/'pgp' need a granular pair style (pair_style gran ...)");
    }
    if (pgp_) {
        double rLo = HUGE_VAL, rHi = 0.0, g[2];
        for (int k = 0; k < atom->nlocal; ++k) {
            rLo = std::fmin(rLo, atom->radius[k]);
            rHi = std::fmax(rHi, atom->radius[k]);
        }
        MPI_Allreduce(&rLo, &g[0], 1, MPI_DOUBLE, MPI_MIN, world);
        MPI_Allreduce(&rHi, &g[1], 1, MPI_DOUBLE, MPI_MAX, world);
        if (g[1] > 0.0 && bfb_heat_pgp_range(g[1], g[0], &model_.lens) / (g[0] + g[1]) > neighbor->contactDistanceFactor) {
            std::ostringstream msg;
            msg << "keyword 'lens': radii " << g[0] << ".." << g[1] << " m need neigh_modify contact_distance_factor "
                << bfb_heat_pgp_range(g[1], g[0], &model_.lens) / (g[0] + g[1]) << " (define the particles before this fix, or set it)";
            fail(error, msg.str());
        }
    }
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

// The pair loop reads, for each neighbour j, one 64-byte record (one cache line) instead
// of eight scattered per-atom arrays, and adds into one 32-byte accumulator: on a bed of
// 5e4 atoms the arrays outgrow the cache and the scattered reads, not the arithmetic,
// set the cost.  ORDERED (newton off with ghost atoms): each pair is evaluated in the
// order of the atom IDs, so that the two ranks holding it compute bit-identical,
// opposite fluxes; without ghosts (or newton on) a pair is met once and the order is free.
template <bool COND, bool PGP, bool ORDERED>
void FixHeatGranBfb::pairLoop(double h, int nlocal, bool newton)
{
    static_assert(sizeof(HeatAtom) == 64, "one pair-loop record per cache line");
    const HeatAtom *const a = packed_;
    HeatAccumulator *const acc = accumulators_;
    const int ntp = atom->ntypes + 1;
    const double *const kfac = contactFactor_.data();
    const double lensFactor = 1.0 + 2.0 * model_.lens.lens;
    const bool exact = model_.exact_pair != 0;
    const int contactMode = model_.contact_mode;
    // The lens table of the last size pair met (one size class: always this one).
    const bfb_heat_pgp_table *table = nullptr;
    double tableRi = -1.0, tableRj = -1.0;
    NeighList *list = pair_->list;
    for (int ii = 0; ii < list->inum; ++ii) {
        const int i = list->ilist[ii];
        const HeatAtom ai = a[i];
        if (ai.type < 0) continue; // not in the group
        const int *jlist = list->firstneigh[i];
        const int jnum = list->numneigh[i];
        // i's sums in registers, in the order the pairs add to them
        double sumPp = acc[i].pp, sumPgp = acc[i].pgp, sumContacts = acc[i].contacts;
        for (int jj = 0; jj < jnum; ++jj) {
            const int j = jlist[jj] & NEIGHMASK;
            const HeatAtom &aj = a[j];
            if (aj.type < 0) continue;
            const double dx = ai.x - aj.x, dy = ai.y - aj.y, dz = ai.z - aj.z;
            const double rsq = dx * dx + dy * dy + dz * dz;
            const double ri = ai.r, rj = aj.r;
            const double reach = PGP ? (ri > rj ? ri * lensFactor + rj : rj * lensFactor + ri) : ri + rj;
            if (rsq >= reach * reach) continue;
            const bool iFirst = ORDERED ? ai.tag < aj.tag : true;
            const double r1 = iFirst ? ri : rj, r2 = iFirst ? rj : ri;
            const double l = std::sqrt(rsq);
            const bool touching = l < r1 + r2;
            double hPp = 0.0, hPgp = 0.0; // conductances, W/K (bfb_heat_pair)
            if (COND && touching) {
                const int t1 = iFirst ? ai.type : aj.type, t2 = iFirst ? aj.type : ai.type;
                hPp = bfb_heat_contact_conductance_inline(kfac[t1 * ntp + t2], r1, r2, l, contactMode);
            }
            if (PGP) {
                const double kg = iFirst ? 0.5 * (ai.kg + aj.kg) : 0.5 * (aj.kg + ai.kg);
                if (kg > 0.0) {
                    double I;
                    if (usePgpTable_) {
                        if (ri != tableRi || rj != tableRj) {
                            table = pgpTable(ri, rj);
                            tableRi = ri;
                            tableRj = rj;
                        }
                        I = table ? bfb_heat_pgp_table_integral_inline(table, l)
                                  : bfb_heat_pgp_integral(r1, r2, l, &model_.lens);
                    } else {
                        I = bfb_heat_pgp_integral(r1, r2, l, &model_.lens);
                    }
                    hPgp = kg * I;
                }
            }
            double phi = 1.0;
            if (exact && (hPp > 0.0 || hPgp > 0.0)) {
                const double lambda = (hPp + hPgp) * (iFirst ? ai.invC + aj.invC : aj.invC + ai.invC);
                phi = bfb_heat_exchange_factor_inline(lambda * h);
            }
            const double dT = iFirst ? aj.T - ai.T : ai.T - aj.T;
            const double sign = iFirst ? 1.0 : -1.0;
            const bool touchJ = newton || j < nlocal;
            HeatAccumulator &accJ = acc[j];
            if (COND) {
                const double qPp = hPp * phi * dT; // into 'first'
                sumPp += sign * qPp;
                if (touchJ) accJ.pp -= sign * qPp;
            }
            if (PGP) {
                const double qPgp = hPgp * phi * dT;
                sumPgp += sign * qPgp;
                if (touchJ) accJ.pgp -= sign * qPgp;
            }
            if (touching) {
                sumContacts += 1.0;
                if (touchJ) accJ.contacts += 1.0;
            }
        }
        acc[i].pp = sumPp;
        acc[i].pgp = sumPgp;
        acc[i].contacts = sumContacts;
    }
}

void FixHeatGranBfb::evaluate()
{
    const double h = every_ * update->dt; // the fluxes are held for N steps
    const int nlocal = atom->nlocal;
    const int *mask = atom->mask, *type = atom->type;
    const int *tag = atom->tag;
    const double *radius = atom->radius, *rmass = atom->rmass;

    if (pair_) {
        const bool newton = force->newton_pair != 0;
        fixTemp_->do_forward_comm();
        if (fixGasConductivity_) fixGasConductivity_->do_forward_comm();
        updatePointers();
        const double *kgAtom = fixGasConductivity_ ? fixGasConductivity_->vector_atom : nullptr;
        const int nall = nlocal + atom->nghost;
        const int nzero = nlocal + (newton ? atom->nghost : 0);
        double **x = atom->x;
        reservePairBuffers(nall > 0 ? nall : 1);
        HeatAtom *const a = packed_;
        const bool all = igroup == 0;
        for (int k = 0; k < nall; ++k) {
            a[k].x = x[k][0];
            a[k].y = x[k][1];
            a[k].z = x[k][2];
            a[k].r = radius[k];
            a[k].T = temp_[k];
            a[k].invC = 1.0 / (rmass[k] * capacity_[type[k]]); // 1/(m c_p), 1/(J/K)
            a[k].kg = kgAtom ? kgAtom[k] : gasConductivity_;
            a[k].type = (all || (mask[k] & groupbit)) ? type[k] : -1;
            a[k].tag = tag[k];
        }
        std::memset(static_cast<void *>(accumulators_), 0, sizeof(HeatAccumulator) * nall);
        const bool ordered = !newton && atom->nghost > 0;
        if (conduction_ && pgp_) ordered ? pairLoop<true, true, true>(h, nlocal, newton)
                                         : pairLoop<true, true, false>(h, nlocal, newton);
        else if (conduction_) ordered ? pairLoop<true, false, true>(h, nlocal, newton)
                                      : pairLoop<true, false, false>(h, nlocal, newton);
        else ordered ? pairLoop<false, true, true>(h, nlocal, newton)
                     : pairLoop<false, true, false>(h, nlocal, newton);
        const HeatAccumulator *const acc = accumulators_;
        double *const qpp = qpp_, *const qpgp = qpgp_, *const contacts = contacts_;
        for (int k = 0; k < nzero; ++k) {
            if (qpp) qpp[k] = acc[k].pp;
            if (qpgp) qpgp[k] = acc[k].pgp;
            contacts[k] = acc[k].contacts;
        }
        if (newton) {
            if (fixQpp_) fixQpp_->do_reverse_comm();
            if (fixQpgp_) fixQpgp_->do_reverse_comm();
            fixContacts_->do_reverse_comm();
        }
    }
    if (radiation_) {
        updatePointers();
        const double *tenvAtom = fixTenv_ ? fixTenv_->vector_atom : nullptr;
        if (tenvMode_ == TENV_MEAN) {
            const double mean4 = environmentMeanTemperature();
            const double c = emissivity_ * BFB_STEFAN_BOLTZMANN * 4.0 * M_PI;
            for (int i = 0; i < nlocal; ++i) {
                if (!(mask[i] & groupbit)) { qrad_[i] = 0.0; continue; }
                const double t2 = temp_[i] * temp_[i];
                qrad_[i] = c * radius[i] * radius[i] * (mean4 - t2 * t2);
            }
        } else {
            for (int i = 0; i < nlocal; ++i) {
                const double te = tenvAtom ? tenvAtom[i] : tenv_;
                qrad_[i] = (mask[i] & groupbit) ? bfb_heat_radiation(emissivity_, radius[i], temp_[i], te) : 0.0;
            }
        }
    }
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
    const int *mask = atom->mask, *type = atom->type;
    const double *rmass = atom->rmass;
    const double *const capacity = capacity_.data();
    double *const temp = temp_, *const qgp = qgp_, *const heatFlux = heatFlux_;
    const double *const heatSource = heatSource_;
    const double *const qpp = qpp_, *const qpgp = qpgp_, *const qrad = qrad_;
    const int bit = groupbit;
    const bool added = heldFluxesBeforePostForce_;
    const bool needOwn = !added || qgp; // the held fluxes are read only if not yet in heatFlux, or for q_gp
    for (int i = 0; i < nlocal; ++i) {
        if (!(mask[i] & bit)) continue;
        double own = 0.0;
        if (needOwn) {
            if (qpp) own += qpp[i];
            if (qpgp) own += qpgp[i];
            if (qrad) own += qrad[i];
        }
        const double total = added ? heatFlux[i] : heatFlux[i] + own; // W
        if (qgp) qgp[i] = total - own;
        heatFlux[i] = total;
        temp[i] = bfb_heat_advance(temp[i], total + heatSource[i], rmass[i] * capacity[type[i]], dt);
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
