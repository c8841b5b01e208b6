/* test_bad.c -- see test_list.h */
#include <string.h>
#include "test.h"
#include "util.h"
