/*
 * Keys written indented (indented_key.h).
 */
#include "indented_key.h"

#include <ctype.h>
#include <string.h>

int indented_key_split(const char *line, char *key, size_t cap,
                       const char **value) {
  size_t len = 0;
  const char *p;
  if (!isalpha((unsigned char)line[0]) && line[0] != '_')
    return 0;
  while (isalnum((unsigned char)line[len]) || line[len] == '_')
    len++;
  p = line + len;
  while (*p == ' ' || *p == '\t')
    p++;
  if ((*p != '=' && *p != ':') || len >= cap)
    return 0;
  memcpy(key, line, len);
  key[len] = '\0';
  for (p++; *p == ' ' || *p == '\t'; p++)
    ;
  *value = p;
  return 1;
}
