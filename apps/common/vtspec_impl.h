/*
 * app_spec_impl -- what the parts of app_spec (vtspec.c, vtspec_params.c,
 * vtspec_irreg.c, vtspec_model.c) share among themselves.  Not for the
 * programs: they include vtspec.h.
 */
#ifndef APP_VTSPEC_IMPL_H
#define APP_VTSPEC_IMPL_H

#include "vtspec.h"

/* Where a setting comes from: a file line (errors exit 65) or the command
 * line (usage errors, 64; opt names the option, "" for -s). */
struct spec_origin {
    const char *file;
    unsigned long line;
    const char *opt;
};

/* vtspec_params.c */
/** Set key (a key or an alias) from the text value; errors as o says. */
void spec_apply_setting(app_spec_run *r, const char *key, const char *text,
                        const struct spec_origin *o);
/** libvtc's check of all parameters of r (usage errors). */
void spec_check_parameters(const app_spec_run *r);

/* vtspec_irreg.c */
/** Parse one -i spec into r (usage errors). */
void spec_parse_irreg(struct app_spec_irreg *r, const char *spec);
/** A usage error about -i r->spec: "-i 'SPEC': MESSAGE", exit 64. */
APP_NORETURN void spec_bad(const struct app_spec_irreg *r, const char *fmt, ...) APP_PRINTF(2, 3);
/** The next NAME=VALUE field of an -i spec at *p (fields end at a comma): its
 *  index in names (NULL-terminated), also set in *seen, and its value's start
 *  and length.  *p moves past the comma, or becomes NULL after the last
 *  field.  An empty field, one without '=', a name not in names (known lists
 *  them for the message) or one given twice: spec_bad. */
int spec_field(const struct app_spec_irreg *r, const char **p, const char *const *names,
               const char *known, unsigned *seen, const char **v, size_t *vlen);
/** A field's value as a real; spec_bad "NAME: not a number: 'VALUE'". */
double spec_real(const struct app_spec_irreg *r, const char *name, const char *v, size_t vlen);
/** Largest finite end of the irregularities, or -HUGE_VAL. */
double spec_irreg_end(const app_spec *sp);
/** Add the irregularities to m; 0 or an exit status with a message. */
int spec_add_irregularities(const app_spec *sp, vtc_model *m, char *buf, size_t n);

/* vtspec_flat.c */
/** Parse the fields of a flat:... spec (after "flat:") into r (usage errors). */
void spec_parse_flat(struct app_spec_irreg *r, const char *fields);

/* vtspec_support.c */
/** Parse the fields of a void:... or fastener:... spec (kind one of
 *  APP_SPEC_IRR_VOID, APP_SPEC_IRR_FASTENER) into r (usage errors). */
void spec_parse_support(struct app_spec_irreg *r, int kind, const char *fields);

#endif /* APP_VTSPEC_IMPL_H */
