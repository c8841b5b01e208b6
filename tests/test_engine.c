/* test_engine.c -- see test_list.h */
#include <string.h>
#include "test.h"
#include "util.h"
