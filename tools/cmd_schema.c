/*
 * cmd_schema.c -- `blocksim schema`: a JSON Schema (draft 2020-12) of the
 * model format, generated from the block registry, so that an editor with
 * a YAML language server completes and checks models as they are typed:
 *
 *   blocksim schema > blocksim.schema.json
 *   # yaml-language-server: $schema=blocksim.schema.json     (first line of a model)
 *
 * What it says, all from data the loader itself checks against: the top
 * keys; parameters (names: expressions); the simulation keys
 * (bs_simulation_settings) with their defaults and choices; blocks, each
 * type of the registry with its parameters (bs_param_spec: kind, default,
 * required, one-line doc, and no other key); subsystem, inport and outport
 * blocks; connections ({from, to} with to a name or a list); and swap
 * files (a file with `swap:` is one).  Numbers are expressions, so a
 * number may also be a text ("k/m"); the schema checks shape and names,
 * the loader the rest (an unknown parameter name inside an expression, a
 * port that does not exist...).  docs/blocksim.schema.json is this output
 * (tests/test_schema.c keeps it current and validates every model in the
 * repository against it).
 */
#include <stdlib.h>
#include <string.h>

#include "blocksim/block.h"
#include "cli.h"

#define NAME_PATTERN "^[A-Za-z_][A-Za-z0-9_]*$"
#define PATH_PATTERN "^[A-Za-z_][A-Za-z0-9_]*(/[A-Za-z_][A-Za-z0-9_]*)*$"

static void str(const char *s)
{
    bs_json_string(stdout, s);
}

static const char *kind_def(bs_param_kind k)
{
    static const char *const defs[] = {"number", "vector", "matrix", "polynomial", "text",
                                       "texts", "polynomial_z"};
    return defs[k];
}

/* A default written as YAML ("0", "[0]", "hann", "\"+\"") as JSON. */
static void default_value(const char *y)
{
    char *end;
    strtod(y, &end);
    if (*y && !*end && !strchr(y, 'x') && strcmp(y, "nan") && strcmp(y, "inf")) {
        fputs(y[0] == '.' ? "0" : "", stdout);
        fputs(y, stdout);
        return;
    }
    size_t n = strlen(y);
    if (n >= 2 && (y[0] == '"' || y[0] == '\'') && y[n - 1] == y[0]) {
        printf("\"%.*s\"", (int)(n - 2), y + 1);
        return;
    }
    if (n >= 2 && y[0] == '[' && y[n - 1] == ']') {  /* a flow list of numbers */
        char *copy = strndup(y + 1, n - 2);
        fputc('[', stdout);
        int first = 1;
        for (char *item = copy ? strtok(copy, ", ") : NULL; item; item = strtok(NULL, ", ")) {
            printf("%s", first ? "" : ", ");
            first = 0;
            strtod(item, &end);
            if (*end)
                str(item);
            else
                fputs(item, stdout);
        }
        fputc(']', stdout);
        free(copy);
        return;
    }
    str(y);
}

static void value_defs(void)
{
    printf("    \"number\": {\"description\": \"a number, or an expression of the parameters "
           "(\\\"k/m\\\", \\\"2*pi*f\\\")\", \"type\": [\"number\", \"string\"]},\n"
           "    \"vector\": {\"description\": \"a number or a list of them\", \"anyOf\": "
           "[{\"$ref\": \"#/$defs/number\"}, {\"type\": \"array\", \"minItems\": 1, \"items\": "
           "{\"$ref\": \"#/$defs/number\"}}]},\n"
           "    \"matrix\": {\"description\": \"a number, a row, or a list of rows\", "
           "\"anyOf\": [{\"$ref\": \"#/$defs/vector\"}, {\"type\": \"array\", \"minItems\": 1, "
           "\"items\": {\"type\": \"array\", \"minItems\": 1, \"items\": {\"$ref\": "
           "\"#/$defs/number\"}}}]},\n"
           "    \"polynomial\": {\"description\": \"coefficients, highest power first, or an "
           "expression in s (\\\"m*s^2 + c*s + k\\\")\", \"anyOf\": [{\"$ref\": "
           "\"#/$defs/vector\"}]},\n"
           "    \"polynomial_z\": {\"description\": \"coefficients, highest power first, or "
           "an expression in z (\\\"(z - 0.5)^2\\\")\", \"anyOf\": [{\"$ref\": "
           "\"#/$defs/vector\"}]},\n"
           "    \"text\": {\"type\": [\"string\", \"number\"]},\n"
           "    \"texts\": {\"anyOf\": [{\"$ref\": \"#/$defs/text\"}, {\"type\": \"array\", "
           "\"minItems\": 1, \"items\": {\"$ref\": \"#/$defs/text\"}}]},\n"
           "    \"ranged_parameter\": {\"description\": \"a parameter with its range, unit "
           "and doc (a slider in the lab)\", \"type\": \"object\", \"required\": [\"value\"], "
           "\"additionalProperties\": false, \"properties\": {\"value\": {\"$ref\": "
           "\"#/$defs/number\"}, \"min\": {\"$ref\": \"#/$defs/number\"}, \"max\": {\"$ref\": "
           "\"#/$defs/number\"}, \"unit\": {\"$ref\": \"#/$defs/text\"}, \"doc\": {\"$ref\": "
           "\"#/$defs/text\"}}},\n");
}

static void parameters_def(const char *name, const char *pattern, const char *what)
{
    printf("    \"%s\": {\"description\": ", name);
    str(what);
    printf(", \"type\": [\"object\", \"null\"], \"propertyNames\": {\"pattern\": \"%s\"}, "
           "\"additionalProperties\": {\"anyOf\": [{\"$ref\": \"#/$defs/number\"}, "
           "{\"$ref\": \"#/$defs/ranged_parameter\"}]}},\n", pattern);
}

/* "a|b|c" as a JSON array of texts. */
static void choice_list(const char *choices)
{
    printf("[");
    for (const char *c = choices; *c;) {
        size_t n = strcspn(c, "|");
        char one[128];
        snprintf(one, sizeof one, "%.*s", (int)n, c);
        printf("%s", c == choices ? "" : ", ");
        str(one);
        c += n + (c[n] == '|');
    }
    printf("]");
}

static void simulation_def(void)
{
    printf("    \"simulation\": {\"description\": \"solver and output settings\", \"type\": "
           "[\"object\", \"null\"], \"additionalProperties\": false, \"properties\": {");
    for (const bs_setting_spec *k = bs_simulation_settings; k->name; k++) {
        printf("%s\n      ", k == bs_simulation_settings ? "" : ",");
        str(k->name);
        printf(": {\"description\": ");
        str(k->doc);
        if (k->choices) {
            printf(", \"enum\": ");
            choice_list(k->choices);
        } else {
            printf(", \"$ref\": \"#/$defs/%s\"", k->text ? "text" : "number");
        }
        if (k->fallback) {
            printf(", \"default\": ");
            default_value(k->fallback);
        }
        printf("}");
    }
    printf("}},\n");
}

/* One block type's mapping: its type, its parameters, nothing else. */
static void block_type_def(const bs_block_type *t)
{
    printf("    \"block_%s\": {\"description\": ", t->name);
    str(t->summary);
    printf(", \"type\": \"object\", \"additionalProperties\": false, \"properties\": {\n"
           "      \"type\": {\"const\": \"%s\"}", t->name);
    for (const bs_param_spec *p = t->params; p && p->name; p++) {
        printf(",\n      ");
        str(p->name);
        printf(": {\"description\": ");
        str(p->doc);
        if (p->choices && p->kind == BS_P_STRING) {
            printf(", \"enum\": ");
            choice_list(p->choices);
        } else if (p->choices) {   /* one of them, or a list of them */
            printf(", \"anyOf\": [{\"enum\": ");
            choice_list(p->choices);
            printf("}, {\"type\": \"array\", \"minItems\": 1, \"items\": {\"enum\": ");
            choice_list(p->choices);
            printf("}}]");
        } else {
            printf(", \"$ref\": \"#/$defs/%s\"", kind_def(p->kind));
        }
        if (p->fallback) {
            printf(", \"default\": ");
            default_value(p->fallback);
        }
        printf("}");
    }
    printf("}, \"required\": [\"type\"");
    for (const bs_param_spec *p = t->params; p && p->name; p++)
        if (p->required)
            printf(", "), str(p->name);
    printf("]},\n");
}

static void structural_defs(void)
{
    printf("    \"block_subsystem\": {\"description\": \"a diagram used as one block: from a "
           "file (relative to this one) or written here; its parameters are passed values "
           "(expressions in this diagram's scope)\", \"type\": \"object\", "
           "\"additionalProperties\": false, \"properties\": {\n"
           "      \"type\": {\"const\": \"subsystem\"},\n"
           "      \"file\": {\"description\": \"the sub-diagram's model file\", \"type\": "
           "\"string\", \"minLength\": 1},\n"
           "      \"parameters\": {\"$ref\": \"#/$defs/parameters\"},\n"
           "      \"blocks\": {\"$ref\": \"#/$defs/blocks\"},\n"
           "      \"connections\": {\"$ref\": \"#/$defs/connections\"},\n"
           "      \"description\": {\"type\": \"string\"}},\n"
           "      \"required\": [\"type\"], \"oneOf\": [{\"required\": [\"file\"], \"not\": "
           "{\"anyOf\": [{\"required\": [\"blocks\"]}, {\"required\": [\"connections\"]}]}}, "
           "{\"required\": [\"blocks\"], \"not\": {\"required\": [\"file\"]}}]},\n");
    for (int out = 0; out < 2; out++)
        printf("    \"block_%s\": {\"description\": \"an %s of a sub-diagram: the including "
               "diagram wires it as SUBSYSTEM.NAME or SUBSYSTEM.NUMBER\", \"type\": \"object\", "
               "\"additionalProperties\": false, \"properties\": {\"type\": {\"const\": \"%s\"}, "
               "\"port\": {\"description\": \"its number (default: by order)\", \"type\": "
               "[\"integer\", \"string\"], \"minimum\": 1}, \"description\": {\"type\": "
               "\"string\"}}, \"required\": [\"type\"]},\n", out ? "outport" : "inport",
               out ? "output" : "input", out ? "outport" : "inport");
}

static void block_def(void)
{
    static const char *const structural[] = {"subsystem", "inport", "outport", NULL};
    printf("    \"block\": {\"type\": \"object\", \"required\": [\"type\"], \"properties\": "
           "{\"type\": {\"description\": \"the block type (blocksim blocks lists them)\", "
           "\"enum\": [");
    for (int i = 0; bs_block_types[i]; i++)
        printf("%s", i ? ", " : ""), str(bs_block_types[i]->name);
    for (int i = 0; structural[i]; i++)
        printf(", "), str(structural[i]);
    printf("]}},\n      \"allOf\": [");
    int first = 1;
    for (int i = 0; bs_block_types[i]; i++, first = 0)
        printf("%s\n        {\"if\": {\"properties\": {\"type\": {\"const\": \"%s\"}}}, "
               "\"then\": {\"$ref\": \"#/$defs/block_%s\"}}", first ? "" : ",",
               bs_block_types[i]->name, bs_block_types[i]->name);
    for (int i = 0; structural[i]; i++)
        printf(",\n        {\"if\": {\"properties\": {\"type\": {\"const\": \"%s\"}}}, "
               "\"then\": {\"$ref\": \"#/$defs/block_%s\"}}", structural[i], structural[i]);
    printf("]},\n");
}

static void sections_defs(void)
{
    printf("    \"blocks\": {\"description\": \"name: {type: ..., parameters of the type}\", "
           "\"type\": \"object\", \"propertyNames\": {\"pattern\": \"" NAME_PATTERN "\"}, "
           "\"additionalProperties\": {\"$ref\": \"#/$defs/block\"}},\n"
           "    \"end\": {\"description\": \"BLOCK or BLOCK.PORT (a port by name or number; "
           "SUBSYSTEM.PORT for a subsystem's)\", \"type\": \"string\", \"minLength\": 1},\n"
           "    \"connection\": {\"type\": \"object\", \"additionalProperties\": false, "
           "\"required\": [\"from\", \"to\"], \"properties\": {\"from\": {\"$ref\": "
           "\"#/$defs/end\"}, \"to\": {\"description\": \"one input or a list (fan-out)\", "
           "\"anyOf\": [{\"$ref\": \"#/$defs/end\"}, {\"type\": \"array\", \"minItems\": 1, "
           "\"items\": {\"$ref\": \"#/$defs/end\"}}]}}},\n"
           "    \"connections\": {\"description\": \"wires from an output to one or more "
           "inputs\", \"type\": [\"array\", \"null\"], \"items\": {\"$ref\": "
           "\"#/$defs/connection\"}},\n");
    printf("    \"model\": {\"description\": \"a blocksim model (a diagram)\", \"type\": "
           "\"object\", \"additionalProperties\": false, \"required\": [\"blocks\"], "
           "\"properties\": {\n"
           "      \"title\": {\"type\": [\"string\", \"null\"]},\n"
           "      \"description\": {\"type\": [\"string\", \"null\"]},\n"
           "      \"parameters\": {\"$ref\": \"#/$defs/parameters\"},\n"
           "      \"simulation\": {\"$ref\": \"#/$defs/simulation\"},\n"
           "      \"blocks\": {\"$ref\": \"#/$defs/blocks\"},\n"
           "      \"connections\": {\"$ref\": \"#/$defs/connections\"}}},\n");
    printf("    \"names\": {\"anyOf\": [{\"type\": \"string\", \"pattern\": \"" PATH_PATTERN
           "\"}, {\"type\": \"array\", \"items\": {\"type\": \"string\", \"pattern\": \""
           PATH_PATTERN "\"}}]},\n"
           "    \"swap\": {\"description\": \"a swap file: edits applied to a model (blocksim "
           "run MODEL --with FILE)\", \"type\": \"object\", \"additionalProperties\": false, "
           "\"required\": [\"swap\"], \"properties\": {\n"
           "      \"swap\": {\"description\": \"what it changes\", \"type\": \"string\"},\n"
           "      \"parameters\": {\"$ref\": \"#/$defs/swap_parameters\"},\n"
           "      \"simulation\": {\"$ref\": \"#/$defs/simulation\"},\n"
           "      \"remove\": {\"description\": \"blocks dropped with their wires\", \"$ref\": "
           "\"#/$defs/names\"},\n"
           "      \"replace\": {\"description\": \"blocks replaced whole, keeping their "
           "wires\", \"type\": [\"object\", \"null\"], \"propertyNames\": {\"pattern\": \""
           PATH_PATTERN "\"}, \"additionalProperties\": {\"$ref\": \"#/$defs/block\"}},\n"
           "      \"set\": {\"description\": \"some keys of blocks changed\", \"type\": "
           "[\"object\", \"null\"], \"propertyNames\": {\"pattern\": \"" PATH_PATTERN "\"}, "
           "\"additionalProperties\": {\"type\": \"object\", \"not\": {\"required\": "
           "[\"type\"]}}},\n"
           "      \"blocks\": {\"description\": \"blocks added\", \"type\": [\"object\", "
           "\"null\"], \"propertyNames\": {\"pattern\": \"" PATH_PATTERN "\"}, "
           "\"additionalProperties\": {\"$ref\": \"#/$defs/block\"}},\n"
           "      \"connections\": {\"$ref\": \"#/$defs/connections\"},\n"
           "      \"disconnect\": {\"description\": \"inputs whose wire is dropped\", "
           "\"anyOf\": [{\"$ref\": \"#/$defs/end\"}, {\"type\": \"array\", \"items\": "
           "{\"$ref\": \"#/$defs/end\"}}]}}}\n");
}

static const bs_option no_options[] = {{NULL, NULL, 0, NULL, NULL}};
static const bs_command_spec schema_spec = {
    "schema", NULL, "print the JSON Schema (draft 2020-12) of model and swap files, from the "
    "block registry; for editors: blocksim schema > blocksim.schema.json, then a model's first "
    "line # yaml-language-server: $schema=blocksim.schema.json", no_options, 0, 0, 0, NULL};

static int no_option(void *ctx, const bs_option *o, char *value)
{
    return 0;
}

int bs_cmd_schema(int argc, char **argv)
{
    char *pos[1];
    int n_pos, rc = bs_options_parse(&schema_spec, argc, argv, no_option, NULL, pos, &n_pos);
    if (rc)
        return rc == 1 ? 0 : rc;
    printf("{\n  \"$schema\": \"https://json-schema.org/draft/2020-12/schema\",\n"
           "  \"title\": \"blocksim model or swap file\",\n"
           "  \"description\": \"generated by `blocksim schema` (blocksim %s) from its block "
           "registry\",\n"
           "  \"type\": \"object\",\n"
           "  \"if\": {\"required\": [\"swap\"]}, \"then\": {\"$ref\": \"#/$defs/swap\"}, "
           "\"else\": {\"$ref\": \"#/$defs/model\"},\n  \"$defs\": {\n", BS_VERSION);
    value_defs();
    parameters_def("parameters", NAME_PATTERN, "name: a number or an expression of the "
                   "parameters above it");
    parameters_def("swap_parameters", PATH_PATTERN, "a parameter set (in place) or added (at "
                   "the end); SUBSYSTEM/NAME: what a subsystem is passed");
    simulation_def();
    for (int i = 0; bs_block_types[i]; i++)
        block_type_def(bs_block_types[i]);
    structural_defs();
    block_def();
    sections_defs();
    printf("  }\n}\n");
    return ferror(stdout) ? 1 : 0;
}
