/*
 * The commands on the load cycle of a case at one N:
 *   fretwear stress CASE.ini --N N --points POINTS.csv --out OUT.csv
 *                   [--instants M]
 *   fretwear fatigue CASE.ini --N N --points POINTS.csv --out OUT.csv
 * (stress_cmd.c). Both return the CLI's exit status (0, 1 refused or
 * failed, 2 usage).
 */
#ifndef FRETWEAR_CLI_STRESS_CMD_H
#define FRETWEAR_CLI_STRESS_CMD_H

int cmd_stress(int argc, char **argv);
int cmd_fatigue(int argc, char **argv);

#endif /* FRETWEAR_CLI_STRESS_CMD_H */
