/* bfbBubbles: tracking of bubbles between consecutive times. */
#define _POSIX_C_SOURCE 200809L
#include "analysis.h"
#include "util.h"

#include <stdint.h>
#include <stdlib.h>

typedef struct { int64_t key; double w; } pair_t;

static int cmp_pair(const void *a, const void *b)
{
    int64_t x = ((const pair_t *)a)->key, y = ((const pair_t *)b)->key;
    return (x > y) - (x < y);
}

/* Bubbles of consecutive times are matched by overlap (shared cells weighted by
 * their current gas volume); a one-to-one match continues a track and gives
 * the rise velocity; several parents mark a coalescence, several children a
 * split. The largest overlap inherits the track. */
void bfb_track(bfb_ctx *C, int ti, double t, long first, long nb)
{
    bfb_mesh *m = &C->m;
    bfb_bubble *cur = C->all.v + first;
    if (C->prev_nb < 0) {
        for (long j = 0; j < nb; j++) cur[j].track = C->next_track++;
        return;
    }
    bfb_bubble *prev = C->all.v + C->prev_first;
    long np = C->prev_nb;
    long npairs = 0, cap = 1024;
    pair_t *pr = bfb_xcalloc((size_t)cap, sizeof *pr);
    for (long c = 0; c < m->ncells; c++) {
        int32_t a = C->prev_label[c], b = C->label[c];
        if (a < 0 || b < 0) continue;
        if (npairs == cap) { cap *= 2; pr = bfb_xrealloc(pr, sizeof *pr * (size_t)cap); }
        pr[npairs].key = (int64_t)a * nb + b;
        pr[npairs].w = m->cell_vol[c];
        npairs++;
    }
    qsort(pr, (size_t)npairs, sizeof *pr, cmp_pair);
    long u = 0;
    for (long k = 0; k < npairs; k++) {
        if (u > 0 && pr[u - 1].key == pr[k].key) pr[u - 1].w += pr[k].w;
        else pr[u++] = pr[k];
    }
    int32_t *best_succ = bfb_xcalloc((size_t)(np ? np : 1), sizeof(int32_t));
    double *best_succ_w = bfb_xcalloc((size_t)(np ? np : 1), sizeof(double));
    int32_t *best_pred = bfb_xcalloc((size_t)(nb ? nb : 1), sizeof(int32_t));
    double *best_pred_w = bfb_xcalloc((size_t)(nb ? nb : 1), sizeof(double));
    for (long i = 0; i < np; i++) { best_succ[i] = -1; prev[i].nsucc = 0; }
    for (long j = 0; j < nb; j++) { best_pred[j] = -1; cur[j].npred = 0; }
    for (long k = 0; k < u; k++) {
        long a = (long)(pr[k].key / nb), b = (long)(pr[k].key % nb);
        prev[a].nsucc++;
        cur[b].npred++;
        if (pr[k].w > best_succ_w[a]) { best_succ_w[a] = pr[k].w; best_succ[a] = (int32_t)b; }
        if (pr[k].w > best_pred_w[b]) { best_pred_w[b] = pr[k].w; best_pred[b] = (int32_t)a; }
    }
    double dt = t - C->prev_time;
    int coal = 0, split = 0;
    for (long j = 0; j < nb; j++) {
        int32_t a = best_pred[j];
        if (a >= 0 && best_succ[a] == j) {
            cur[j].track = prev[a].track;
            if (cur[j].npred == 1 && prev[a].nsucc == 1 && dt > 0)
                cur[j].u_rise = (cur[j].height - prev[a].height) / dt;
        } else cur[j].track = C->next_track++;
        if (cur[j].npred >= 2) {
            coal++;
            if (C->ev.n == C->ev.cap) { C->ev.cap = C->ev.cap ? 2 * C->ev.cap : 64; C->ev.v = bfb_xrealloc(C->ev.v, sizeof(bfb_event) * (size_t)C->ev.cap); }
            C->ev.v[C->ev.n++] = (bfb_event){ti, 1, (int)j, cur[j].npred};
        }
    }
    for (long i = 0; i < np; i++)
        if (prev[i].nsucc >= 2) {
            split++;
            if (C->ev.n == C->ev.cap) { C->ev.cap = C->ev.cap ? 2 * C->ev.cap : 64; C->ev.v = bfb_xrealloc(C->ev.v, sizeof(bfb_event) * (size_t)C->ev.cap); }
            C->ev.v[C->ev.n++] = (bfb_event){ti, 2, (int)i, prev[i].nsucc};
        }
    C->ts[ti].coalescences = coal;
    C->ts[ti].splits = split;
    free(pr); free(best_succ); free(best_succ_w); free(best_pred); free(best_pred_w);
}
