/*
 * sweep_table.h -- the table of a parameter sweep (cmd_sweep.c): one row
 * per variant, written readably, as CSV or as JSON, and merged back from
 * the CSV files of shards.  The columns and keys are documented at the
 * top of cmd_sweep.c.
 */
#ifndef BS_SWEEP_TABLE_H
#define BS_SWEEP_TABLE_H

#define BS_SWEEP_MAX_VARIANTS 1000000L /* in one sweep; a merge checks it too */
#define BS_SWEEP_MAX_PARAMS 16     /* swept + tied                           */
#define BS_SWEEP_MAX_METRICS 32
#define BS_SWEEP_NAME_SIZE 256
#define BS_SWEEP_MESSAGE_SIZE 512

/* One variant's row. */
typedef struct {
    int index;                 /* variant index in the whole sweep           */
    double params[BS_SWEEP_MAX_PARAMS];   /* swept, then tied                */
    double metrics[BS_SWEEP_MAX_METRICS]; /* NAN when not available         */
    int failed;                /* 0: complete                                */
    char message[BS_SWEEP_MESSAGE_SIZE];  /* failed: why                     */
} bs_sweep_row;

typedef struct {
    const char *model;         /* for JSON; NULL when merged                 */
    int n_variants;            /* in the whole sweep                         */
    int n_params, n_metrics;   /* columns                                    */
    char param_names[BS_SWEEP_MAX_PARAMS][BS_SWEEP_NAME_SIZE];
    char metric_names[BS_SWEEP_MAX_METRICS][3 * BS_SWEEP_NAME_SIZE];
    bs_sweep_row *rows;        /* in index order; owned by the caller        */
    int n_rows;
} bs_sweep_table;

/* Print t to stdout (readable, or JSON when json) and write it to csv
   when not NULL.  Returns the exit status: 0 all rows complete, 1 a row
   failed or the CSV could not be written. */
int bs_sweep_report(const bs_sweep_table *t, int json, const char *csv);

/* Merge the tables in files[0..n) (from --shard runs) by index and report
   the result as bs_sweep_report does.  A file that is not a sweep table,
   columns that differ, a duplicate or missing index, or a field that is
   not a number of the kind the writer writes: a message and 2. */
int bs_sweep_merge(char *const *files, int n, int json, const char *csv);

#endif
