/*
 * analysis_parts.c -- the analysis commands, part by part.
 *
 * A diagram of independent parts (bs_model_parts: models/suspension.yaml
 * holds Figures 3, 8 and 11 side by side) is analysed one part at a time:
 * analysis_by_part (analysis.h) finds the parts that hold states, picks
 * the one --part names (or the one every block the arguments name is in),
 * and runs the command once per part with --states set to the part's
 * state blocks, introducing each part in the text and gathering them under
 * "parts" in JSON.  --states, named blocks in several parts, or a diagram
 * with one part: the command runs once, on what was asked, as before.
 */
#include <stdlib.h>
#include <string.h>

#include "analysis.h"

typedef struct {
    char *name;                /* the part's name                            */
    char **blocks;             /* its blocks with states, in state order     */
    int n_blocks;
} part_states;

/* "block[2]" -> "block" (into buf) */
static const char *block_of_state(const char *state, char *buf, size_t size)
{
    snprintf(buf, size, "%s", state);
    char *open = strrchr(buf, '[');
    if (open && buf[strlen(buf) - 1] == ']')
        *open = 0;
    return buf;
}

/* "block", "block.port", "src*s^k", "state[k]" -> the block's index, or -1 */
static int block_index(const bs_model *m, const char *named)
{
    char buf[600];
    snprintf(buf, sizeof buf, "%s", named);
    buf[strcspn(buf, ".*[")] = 0;
    return bs_model_block_index(m, buf);
}

/* The part every named block is in: its index, -1 when none is named,
   -2 when they are in several (or one is unknown: the analysis says). */
static int implied_part(const analysis_args *a, const bs_model *m, const bs_parts *p)
{
    const char *named[4 * ANALYSIS_MAX_LIST + 1];
    int n = 0, part = -1;
    for (int i = 0; i < a->n_inputs; i++)
        named[n++] = a->inputs[i];
    for (int i = 0; i < a->n_outputs; i++)
        named[n++] = a->outputs[i];
    for (int i = 0; i < a->n_shape; i++)
        named[n++] = a->shape[i];
    for (int i = 0; i < a->n_ic; i++)
        named[n++] = a->ic_state[i];
    if (a->normalize)
        named[n++] = a->normalize;
    for (int i = 0; i < n; i++) {
        int b = block_index(m, named[i]);
        int k = b < 0 ? -2 : bs_parts_of_block(p, b);
        if (k == -2 || (part >= 0 && k != part))
            return -2;
        part = k;
    }
    return part;
}

int analysis_by_part(const analysis_args *a, analysis_each each)
{
    analysis_args *pa = malloc(sizeof *pa);
    if (!pa)
        return 1;
    *pa = *a;
    if (a->n_states) {                            /* the states given, as given */
        int rc = each(pa);
        free(pa);
        return rc;
    }
    bs_model *m = bs_cli_load_with(a->model, a->swaps, a->n_swaps, a->ov, a->n_ov);
    bs_linear *l = NULL;
    bs_parts *parts = NULL;
    part_states *ps = NULL;
    bs_error err;
    int rc = m ? 0 : 2, n_ps = 0;
    if (rc == 0 && (bs_model_linearize(m, NULL, 0, NULL, 0, NULL, &l, &err) ||
                    bs_model_parts(m, &parts, &err)))
        rc = analysis_fail(&err);
    if (rc == 0 && !(ps = calloc((size_t)bs_parts_count(parts) + 1, sizeof *ps)))
        rc = 1;
    /* the parts that hold states, each with its state blocks in order */
    for (int s = 0; rc == 0 && s < bs_linear_state_count(l); s++) {
        char buf[600];
        const char *block = block_of_state(bs_linear_state_name(l, s), buf, sizeof buf);
        int k = bs_parts_of_block(parts, block_index(m, block)), j = 0;
        while (j < n_ps && strcmp(ps[j].name, bs_parts_name(parts, k)) != 0)
            j++;
        if (j == n_ps) {
            ps[n_ps].name = strdup(bs_parts_name(parts, k));
            ps[n_ps++].blocks = calloc((size_t)bs_linear_state_count(l) + 1, sizeof(char *));
            if (!ps[j].blocks || !ps[j].name) {
                rc = 1;
                break;
            }
        }
        if (ps[j].n_blocks == 0 || strcmp(ps[j].blocks[ps[j].n_blocks - 1], block) != 0)
            if (!(ps[j].blocks[ps[j].n_blocks++] = strdup(block)))
                rc = 1;
    }
    int pick = -1;                                /* -1: every part */
    if (rc == 0 && a->part) {
        const char *names[ANALYSIS_MAX_LIST];
        for (pick = 0; pick < n_ps && strcmp(ps[pick].name, a->part) != 0; pick++)
            names[pick < ANALYSIS_MAX_LIST ? pick : 0] = ps[pick].name;
        if (pick == n_ps) {
            const char *near = bs_suggest(a->part, names, (size_t)(n_ps < ANALYSIS_MAX_LIST
                                                                   ? n_ps : ANALYSIS_MAX_LIST));
            char list[1000] = "";
            for (int j = 0; j < n_ps && strlen(list) < 900; j++)
                snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s", j ? ", " : "",
                         ps[j].name);
            rc = near ? bs_cli_usage_error("--part %s: no such part (did you mean '%s'?)",
                                           a->part, near)
                      : bs_cli_usage_error("--part %s: no such part (the parts with states: %s)",
                                           a->part, n_ps ? list : "none");
        }
    } else if (rc == 0) {
        int k = implied_part(a, m, parts);
        if (k == -2 || n_ps < 2)
            pick = -2;                            /* the whole model */
        for (int j = 0; k >= 0 && j < n_ps; j++)
            if (strcmp(ps[j].name, bs_parts_name(parts, k)) == 0)
                pick = j;
    }
    bs_linear_free(l);
    bs_model_free(m);
    if (rc == 0 && pick == -2) {
        rc = each(pa);
    } else if (rc == 0) {
        int first = pick >= 0 ? pick : 0, last = pick >= 0 ? pick : n_ps - 1;
        if (pick < 0 && a->json)
            printf("{\"model\": "), bs_json_string(stdout, a->model), printf(", \"parts\": [");
        if (pick < 0 && !a->json) {
            printf("%s: %d independent parts, each on its own (--part NAME for one):", a->model,
                   n_ps);
            for (int j = 0; j < n_ps; j++)
                printf("%s %s", j ? "," : "", ps[j].name);
            printf("\n");
        }
        for (int j = first; j <= last && rc == 0; j++) {
            pa->part = ps[j].name;
            pa->n_states = ps[j].n_blocks < ANALYSIS_MAX_LIST ? ps[j].n_blocks : ANALYSIS_MAX_LIST;
            for (int b = 0; b < pa->n_states; b++)
                pa->states[b] = ps[j].blocks[b];
            if (pick < 0 && !a->json)
                printf("\n== part %s\n", ps[j].name);
            if (pick < 0 && a->json && j > first)
                printf(", ");
            fflush(stdout);
            rc = each(pa);
        }
        if (pick < 0 && a->json && rc == 0)
            printf("]}\n");
    }
    for (int j = 0; ps && j < n_ps; j++) {
        for (int b = 0; b < ps[j].n_blocks; b++)
            free(ps[j].blocks[b]);
        free(ps[j].blocks);
        free(ps[j].name);
    }
    free(ps);
    bs_parts_free(parts);
    free(pa);
    return rc;
}

