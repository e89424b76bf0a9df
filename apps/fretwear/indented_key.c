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

const char *indented_uncomment(const char *line, char *buf, size_t cap) {
  size_t len = strlen(line), i;
  if (len >= cap)
    return line;
  memcpy(buf, line, len + 1);
  for (i = 1; i < len; i++)
    if (buf[i] == ';' && (buf[i - 1] == ' ' || buf[i - 1] == '\t')) {
      buf[i] = '\0';
      break;
    }
  for (len = strlen(buf); len > 0 && (buf[len - 1] == ' ' ||
                                      buf[len - 1] == '\t'); len--)
    buf[len - 1] = '\0';
  return buf;
}
