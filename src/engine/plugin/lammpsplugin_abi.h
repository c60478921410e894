/* Declaration of the structure that LAMMPS's `plugin load` expects from a
 * shared object.  The PyPI wheel does not ship LAMMPS's own header for it, so
 * the layout is declared here, field for field as the loader reads it
 * (LAMMPS "Developer_plugins" documentation, version 22 Jul 2025). */
#ifndef HM2D_LAMMPSPLUGIN_ABI_H
#define HM2D_LAMMPSPLUGIN_ABI_H

extern "C" {
typedef void *(hm2d_factory1)(void *);
typedef void *(hm2d_factory2)(void *, int, char **);

typedef struct {
  const char *version;   // LAMMPS version string the plugin was built for
  const char *style;     // "pair", "fix", ...
  const char *name;      // style name used in the input script
  const char *info;      // one-line description printed by `plugin list`
  const char *author;
  union {
    hm2d_factory1 *v1;   // constructor taking (LAMMPS *)
    hm2d_factory2 *v2;   // constructor taking (LAMMPS *, argc, argv)
  } creator;
  void *handle;          // dlopen handle, filled in for the loader
} hm2d_plugin_t;

typedef void (*hm2d_regfunc)(hm2d_plugin_t *, void *);
}

#endif
