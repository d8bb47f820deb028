/* Registers BFBcoupling's LIGGGHTS styles into Debian's prebuilt LIGGGHTS 3.8.
 *
 * LIGGGHTS 3.8 has no plugin loader: its style tables are filled at construction from
 * the styles compiled in.  bfbRegisterStyles() adds ours to a LAMMPS instance before it
 * reads any input.  The liggghtsBFB launcher calls it; so does the coupled solver,
 * which creates LIGGGHTS in-process.  It may be called more than once. */
#ifndef BFB_REGISTER_STYLES_H
#define BFB_REGISTER_STYLES_H

#ifdef __cplusplus
namespace LAMMPS_NS { class LAMMPS; }
// Adds every BFBcoupling style to lmp's fix and pair tables.
void bfbRegisterStyles(LAMMPS_NS::LAMMPS *lmp);
extern "C" {
#endif

/* The same, for C callers: lmp is a LAMMPS_NS::LAMMPS*.  Returns 0 on success. */
int bfb_liggghts_register_styles(void *lmp);

/* The names of the registered styles, as "fix contact/lsd" etc., NULL-terminated. */
const char *const *bfb_liggghts_style_names(void);

#ifdef __cplusplus
}
#endif
#endif
