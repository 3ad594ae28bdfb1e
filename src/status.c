/* Messages for rc_status. */
#include "rc.h"

_Static_assert(RC_NAME_MAX == 64, "RC_ERR_LENGTH's message says 64 bytes");

const char *rc_strerror(rc_status status)
{
  switch (status) {
  case RC_OK: return "success";
  case RC_ERR_NOMEM: return "out of memory";
  case RC_ERR_SYNTAX: return "expected 'name = value'";
  case RC_ERR_UNKNOWN: return "unknown name";
  case RC_ERR_DUPLICATE: return "given twice";
  case RC_ERR_NUMBER: return "not a number";
  case RC_ERR_NONFINITE: return "not a finite number";
  case RC_ERR_BOUND: return "outside its bound";
  case RC_ERR_RANGE: return "out of range";
  case RC_ERR_LAPACK: return "linear algebra failure";
  case RC_ERR_EIGEN: return "eigen-decomposition failed (the modes are not finite)";
  case RC_ERR_SOLVE: return "linear solve failed (singular or not finite)";
  case RC_WARN_TYPICAL: return "outside the typical range for road vehicles";
  case RC_ERR_GRID: return "frequency integral failed (grid: not finite)";
  case RC_ERR_TEXT: return "a control character or invalid UTF-8 in the name";
  case RC_ERR_LENGTH: return "empty, or longer than the 64 bytes a name may have";
  case RC_ERR_QUOTE: return "a quote not closed, text after it, or an escape other than \\\" and \\\\";
  }
  return "unknown error";
}
