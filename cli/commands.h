/* commands: the subcommands of the emerald binary; each returns its exit status. */
#ifndef EM_COMMANDS_H
#define EM_COMMANDS_H

int em_command_render(int argc, char **argv);
int em_command_info(int argc, char **argv);
int em_command_path(int argc, char **argv);
int em_command_sweep(int argc, char **argv);
int em_command_compare(int argc, char **argv);

#endif
