/* signals: a clean stop of a render on SIGTERM (what Slurm and most schedulers send to
 * pre-empt a job), SIGINT (Ctrl-C) and SIGHUP (a closed terminal). The handler only
 * records the signal; the frame loop asks between frames, finishes the frame in flight,
 * waits for the writer, logs a timing row for every written frame, closes the logs and
 * exits 128 + the signal's number. A second signal stops at once (the default action). */
#ifndef EM_SIGNALS_H
#define EM_SIGNALS_H

/* Catches the three signals, except one ignored when the process started (nohup, or a
 * background job of a shell without job control keeps ignoring it). */
void em_signals_catch(void);

/* Puts back what was there before em_signals_catch. */
void em_signals_release(void);

/* The first signal caught since em_signals_catch, or 0. */
int em_signals_caught(void);

/* "SIGTERM", "SIGINT", "SIGHUP" or "signal N". */
const char *em_signal_name(int signal_number);

#endif
