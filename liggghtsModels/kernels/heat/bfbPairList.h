/* bfbPairList: the list of particle pairs a heat model needs, built by binning.
 *
 * fix heat/gran/bfb keeps its own list rather than widening the granular pair style's:
 * the lens of particle-gas-particle conduction reaches past contact, and a wider contact
 * distance would make LIGGGHTS's force loop test every non-touching pair in it, every
 * step, whatever the heat model's 'every' is.  The list is valid as long as no particle
 * moved more than skin/2 since it was built, which is the criterion LIGGGHTS rebuilds its
 * own lists by: so the fix rebuilds it whenever LIGGGHTS has rebuilt its neighbour lists.
 *
 * Which pairs: i local (index < nlocal) and j local or ghost, with centre distance
 *   |x_i - x_j| < r_i + r_j + reach_extra max(r_i, r_j) + skin   (m),
 * local-local pairs once (i < j), then the local-ghost pairs, each once from the local
 * side.  The local-local pairs in contact when the list is built come first, those apart
 * after them, each grouped by i: a four-pair loop then mostly meets four pairs of one kind
 * at a time (in a packed bed, whose contacts persist, four in one cell of the lens table).  A pair is found on both ranks that hold one of its particles, so no reverse
 * communication is needed: each rank adds only to its local particles. */
#ifndef BFB_PAIR_LIST_H
#define BFB_PAIR_LIST_H

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    int i, j; /* indices into the particle arrays; i local */
} bfb_pair;

typedef struct {
    bfb_pair *pairs;  /* n_local_pairs local-local pairs, then the local-ghost ones */
    int n_pairs;      /* all pairs */
    int n_local_pairs; /* pairs with both particles local */
    int capacity;     /* allocated pairs */
    /* scratch kept between builds: the local pairs apart and the local-ghost pairs while
     * building, and the bins */
    bfb_pair *ghost_pairs, *apart_pairs;
    int ghost_capacity, apart_capacity;
    int *bin_start, *bin_atoms, *atom_bin;
    int bins_capacity, bin_atoms_capacity, atom_bin_capacity;
} bfb_pair_list;

void bfb_pair_list_init(bfb_pair_list *list);
void bfb_pair_list_free(bfb_pair_list *list);

/* Builds the list: the k-th particle's x, y, z (m) are position[k * position_stride +
 * 0..2], its radius (m) radius[k * radius_stride] (strides in doubles).  reach_extra >= 0
 * (dimensionless), skin >= 0 (m).  Returns 0, or -1 if memory ran out (the list is then
 * empty). */
int bfb_pair_list_build(bfb_pair_list *list, const double *position, int position_stride, const double *radius,
                        int radius_stride, int nlocal, int nall, double reach_extra, double skin);

#ifdef __cplusplus
}
#endif
#endif
