/* rt_runner.c: robogen's real-time runner of a scenario (`python -m generator rt`).
 *
 * The software-in-the-loop version of the thesis' DS1104 experiment
 * (Chapter IV.9): the harness' own simulation core (harness.c, included with
 * -DHARNESS_LIBRARY and -DHARNESS_LIBRARY_LOG: its step halves, its log) is
 * paced by an absolute clock. Every controller sample (its sample time, the
 * base steps of one period) starts at a deadline k * period on
 * CLOCK_MONOTONIC (clock_nanosleep with TIMER_ABSTIME, never a relative
 * sleep, so errors do not add up); the sample then runs the controller and
 * trajectory and the plant's fixed steps up to the next sample, as the
 * harness does, as fast as it can. SCHED_FIFO is asked for and its grant
 * reported; without it the loop runs at normal priority.
 *
 * Measured per sample: the wake-up latency (the jitter: the time between the
 * deadline and the wake-up), the turnaround (the sample's computation: the
 * controller, the trajectory, the plant's steps and the log row) and the
 * controller step (the blocks' outputs of the sample's first base step, the
 * controller's among them); a sample whose computation ends after the next
 * deadline is an overrun (the next sample then starts at once; the grid of
 * deadlines is kept).
 *
 * Parent protocol, one line each way (stdin: commands, stdout: reports):
 *   start | stop                      run / pause the clock (the simulated time pauses too)
 *   set NAME VALUE                    a variable of the FMU's registry (fmu_variables.h): a
 *                                     parameter, known by name, finite; not dt
 *   pulse JOINT TORQUE DURATION       a torque (N m) on joint JOINT (1..n) for DURATION s
 *   goal X Y Z DURATION               a new motion of the free or line trajectory from its
 *                                     present point to the tool point (m) in DURATION s
 *   payload on|off                    the registry's payload mass (kg) at the tool, plant only
 *   saturation on|off                 the configuration's umax, or none (when it has one)
 *   record on|off                     marks in the events (the whole run is always logged)
 *   quit                              end the run here
 * Every change applies at the next controller sample and is acknowledged by
 *   ack NAME VALUE T                  (T: the sample's time, s; also a line of events.csv)
 * or refused by "error MESSAGE" (nothing applied). Reports: "ready ...",
 * decimated samples "s t qd.. q.. u.. i..", "stat ..." about 4 times a
 * second, then "stats ..." and "end STATUS" (0 done, 3 diverged, 5 tracking
 * lost, 6 a joint limit, or 7 quit before the end).
 *
 * Usage: rt_runner CONFIG LOG EVENTS [DECIMATE [plant-process]]   (the plant in its own process)
 *        rt_runner --plant SHM_NAME CONFIG                          (that process: started by the first)
 * Build (generator/realtime/build.py): cc -std=c99 ... -DSL_LITE -DH_BINDING='"<robot>_harness.h"'
 *   -DFMU_VARIABLES='"fmu_variables.h"' sfunctions/rt_runner.c generated/<robot>/[s]*.c -lm
 */
#define _POSIX_C_SOURCE 200112L /* clock_nanosleep, poll, sched_setscheduler, shm_open, sem_timedwait */
#define HARNESS_LIBRARY
#define HARNESS_LIBRARY_LOG
#define HARNESS_PLANT_HOOKS
#include "harness.c"

#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <sched.h>
#include <semaphore.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "fmi2_lite.h"

/* the variables' table works on an FMU's instance: the simulation, its inputs and the payload */
typedef struct {
    simulation s;
    double tau_in[H_NQ];    /* torque inputs (N m): the present pulses */
    double tau_plant[H_NQ]; /* the plant's disturbance input: the core's disturbance + tau_in */
    double payload;         /* kg, at the tool while the payload is on */
} fmu_instance;

#define FMU_VARIABLE_NAMES
#include FMU_VARIABLES

#define RT_EXIT_QUIT 7
#define RT_MAX_PULSES 64
/* the histograms of latencies and times: 0.1 us bins up to 10 ms (beyond: the last bin) */
#define RT_BINS 100000
#define RT_BIN_NS 100.0
#define RT_LINE 512

typedef struct {
    int joint;
    double value, t_off;
} rt_pulse;

typedef struct {
    unsigned long count, beyond;
    double max_ns, sum_ns;
    unsigned int bins[RT_BINS];
} rt_histogram;

static fmu_instance rt;
static rt_pulse pulses[RT_MAX_PULSES];
static rt_histogram latency, turnaround, ctrl_time, exchange;
static double plant_p0[H_NP], umax0[H_NQ];
static FILE *events;
static long sample_steps; /* base steps per controller sample */
static int payload_on, saturation_on = 1, has_saturation, has_goal;

/* ------------------------------------------------- the plant process (--plant-process)
 *
 * The controller process (this loop, paced) and the plant process (this
 * binary in plant mode, "rt_runner --plant NAME CONFIG", started by it) share
 * one segment of POSIX shared memory, named per run (pid and random bits),
 * unlinked as soon as both have mapped it. Each base step the controller
 * process asks twice, and the plant process answers: "outputs" (the plant's
 * parameters in, its output ports and state out: plant_outputs_hook()) and
 * "advance" (the drive's commands and the disturbance in, the new state and a
 * status out: plant_advance_hook()). The plant process runs the core's own
 * outputs() and plant_advance() on its copy of the simulation; the controller
 * process runs everything else of step_outputs()/step_advance() on the
 * segment's values, so the log is the single process' to the byte. Two
 * process-shared semaphores hand the segment over (a post and a wait
 * synchronise memory); every wait has a timeout and checks the other side. */
#define RT_REQ_OUTPUTS 1
#define RT_REQ_ADVANCE 2
#define RT_REQ_QUIT 3
#define RT_WAIT_NS 100000000L /* one slice of a wait (0.1 s) */
#define RT_ANSWER_SLICES 50   /* the controller waits 5 s for an answer */
#define RT_SPIN_NS 50000.0    /* before blocking, a wait polls for 50 us */

typedef struct {
    sem_t request, answer;
    int kind, status, mapped;
    long step;
    double t;
    double plant_p[H_NP];
    double command[H_NQ], tau_plant[H_NQ];
    int n_sub;
    double sub_h[PWM_MAX_SUBS], sub_v[PWM_MAX_SUBS * H_NQ];
    int num_out;
    double out[SL_MAX_PORTS][SL_MAX_WIDTH];
    double x[SL_MAX_STATES];
} rt_segment;

static double exchange_ns; /* the present sample's round trips to the plant process so far */
static rt_segment *shared;  /* NULL: the plant runs here */
static int plant_mode;      /* this process is the plant process */
static pid_t plant_pid;     /* the plant process (controller side) */
static char shared_name[64];

static void harness_exit(int code)
{
    if (plant_mode) {
        exit(code); /* the controller process sees it and reports */
    }
    printf("end %d\n", code);
    exit(code);
}

static double now_ns(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return 1e9 * (double)t.tv_sec + (double)t.tv_nsec;
}

/* wait on a semaphore for one slice; 1 posted, 0 timed out */
static int wait_slice(sem_t *sem)
{
    struct timespec at;
    const double spin_until = now_ns() + RT_SPIN_NS;
    do { /* a short spin first: the other side usually answers within microseconds */
        if (sem_trywait(sem) == 0) return 1;
    } while (now_ns() < spin_until);
    clock_gettime(CLOCK_REALTIME, &at);
    at.tv_nsec += RT_WAIT_NS;
    if (at.tv_nsec >= 1000000000L) {
        at.tv_nsec -= 1000000000L;
        ++at.tv_sec;
    }
    for (;;) {
        if (sem_timedwait(sem, &at) == 0) return 1;
        if (errno == ETIMEDOUT) return 0;
        if (errno != EINTR) {
            fprintf(stderr, "rt_runner: sem_timedwait failed (errno %d)\n", errno);
            return 0;
        }
    }
}

/* the controller side: the plant process' answer, or the end of the run with a message */
static void await_plant(void)
{
    int k, wstatus;
    for (k = 0; k < RT_ANSWER_SLICES; ++k) {
        if (wait_slice(&shared->answer)) return;
        if (waitpid(plant_pid, &wstatus, WNOHANG) == plant_pid) {
            plant_pid = 0;
            if (WIFEXITED(wstatus)) {
                fprintf(stderr, "rt_runner: the plant process ended (status %d)\n", WEXITSTATUS(wstatus));
                harness_exit(WEXITSTATUS(wstatus) ? WEXITSTATUS(wstatus) : 4);
            }
            fprintf(stderr, "rt_runner: the plant process died (signal %d)\n",
                    WIFSIGNALED(wstatus) ? WTERMSIG(wstatus) : 0);
            harness_exit(4);
        }
    }
    fprintf(stderr, "rt_runner: the plant process did not answer within %.1f s\n", RT_ANSWER_SLICES * 0.1);
    harness_exit(4);
}

static void ask_plant(int kind)
{
    const double begin = now_ns();
    shared->kind = kind;
    sem_post(&shared->request);
    await_plant();
    exchange_ns += now_ns() - begin;
}

static void plant_outputs_hook(simulation *s, double t)
{
    int p;
    if (shared == NULL) {
        outputs(&s->plant, t);
        return;
    }
    shared->t = t;
    memcpy(shared->plant_p, s->c.plant_p, sizeof shared->plant_p);
    ask_plant(RT_REQ_OUTPUTS);
    for (p = 0; p < s->plant.S.num_out; ++p) {
        memcpy(s->plant.S.out[p], shared->out[p], sizeof s->plant.S.out[p]);
    }
    s->plant.S.t = t;
}

static int plant_advance_hook(simulation *s, long step)
{
    if (shared == NULL) {
        return plant_advance(s, step);
    }
    shared->step = step;
    memcpy(shared->command, s->command, sizeof shared->command);
    memcpy(shared->tau_plant, s->plant.S.in_ptrs[1][0], sizeof shared->tau_plant);
    memcpy(shared->plant_p, s->c.plant_p, sizeof shared->plant_p);
    shared->n_sub = s->c.pwm_events ? s->n_sub : 0;
    memcpy(shared->sub_h, s->sub_h, (size_t)shared->n_sub * sizeof(double));
    memcpy(shared->sub_v, s->sub_v, (size_t)shared->n_sub * H_NQ * sizeof(double));
    ask_plant(RT_REQ_ADVANCE);
    memcpy(s->plant.S.x, shared->x, sizeof s->plant.S.x);
    return shared->status;
}

static void add_sample(rt_histogram *h, double ns)
{
    long bin = ns <= 0.0 ? 0 : (long)(ns / RT_BIN_NS);
    if (bin >= RT_BINS) {
        bin = RT_BINS - 1;
        ++h->beyond;
    }
    ++h->bins[bin];
    ++h->count;
    h->sum_ns += ns;
    if (ns > h->max_ns) {
        h->max_ns = ns;
    }
}

/* the upper edge of the bin holding the p-quantile (us); the max when it lies beyond the bins */
static double quantile_us(const rt_histogram *h, double p)
{
    unsigned long need = (unsigned long)ceil(p * (double)h->count), seen = 0;
    long k;
    for (k = 0; k < RT_BINS && h->count > 0; ++k) {
        seen += h->bins[k];
        if (seen >= need) {
            return k == RT_BINS - 1 ? h->max_ns * 1e-3 : (k + 1) * RT_BIN_NS * 1e-3;
        }
    }
    return 0.0;
}

static double mean_us(const rt_histogram *h)
{
    return h->count ? h->sum_ns / (double)h->count * 1e-3 : 0.0;
}

static void event(double t, const char *name, double value)
{
    fprintf(events, "%.9g,%s,%.17g\n", t, name, value);
    printf("ack %s %.17g %.9g\n", name, value, t);
}

/* one finite number, the whole token */
static int number(const char *text, double *out)
{
    char *end;
    if (text == NULL) {
        return 0;
    }
    *out = strtod(text, &end);
    return end != text && *end == '\0' && isfinite(*out);
}

static int on_off(const char *text, int *out)
{
    if (text != NULL && strcmp(text, "on") == 0) {
        *out = 1;
        return 1;
    }
    if (text != NULL && strcmp(text, "off") == 0) {
        *out = 0;
        return 1;
    }
    return 0;
}

static void apply_payload(void)
{
    memcpy(rt.s.c.plant_p, plant_p0, sizeof plant_p0);
    if (payload_on && rt.payload > 0.0) {
        fmu_apply_payload(rt.s.c.plant_p, rt.payload); /* the plant's: the controller's ctrl_p stay */
    }
}

/* one command at the sample of time t; returns 0, 1 (start), 2 (stop) or 3 (quit) */
static int command(char *line, double t, int running)
{
    simulation *s = &rt.s;
    char *verb = strtok(line, " \t\r\n"), *a = strtok(NULL, " \t\r\n"), *b = strtok(NULL, " \t\r\n");
    char *c = strtok(NULL, " \t\r\n"), *d = strtok(NULL, " \t\r\n"), *extra = strtok(NULL, " \t\r\n");
    double x, y, z, w;
    int flag;
    if (verb == NULL) {
        return 0;
    }
    if (!strcmp(verb, "start") && a == NULL) {
        if (!running) event(t, "start", 1.0);
        return 1;
    }
    if (!strcmp(verb, "stop") && a == NULL) {
        if (running) event(t, "stop", 0.0);
        return 2;
    }
    if (!strcmp(verb, "quit") && a == NULL) {
        return 3;
    }
    if (!strcmp(verb, "set") && c == NULL) {
        int access, vr = a != NULL ? fmu_find(a) : -1;
        double *slot = vr >= 0 ? fmu_slot(&rt, (fmi2ValueReference)vr, &access) : NULL;
        if (slot == NULL || access == FMU_OUTPUT || access == FMU_INPUT || !strcmp(a, "dt")) {
            printf("error set: '%s' is not a parameter that can be set\n", a != NULL ? a : "");
        } else if (!number(b, &x)) {
            printf("error set %s: the value must be a finite number\n", a);
        } else if (!strcmp(a, "payload") && x < 0.0) {
            printf("error set payload: the mass must not be negative\n");
        } else {
            *slot = x;
            if (!strcmp(a, "payload")) apply_payload();
            event(t, a, x);
        }
        return 0;
    }
    if (!strcmp(verb, "goal") && extra == NULL) {
        if (!has_goal) {
            printf("error goal: the scenario's trajectory takes no goal (free and line do)\n");
        } else if (!number(a, &x) || !number(b, &y) || !number(c, &z) || !number(d, &w) || !(w > 0.0)) {
            printf("error goal: expected X Y Z (m) DURATION (> 0 s)\n");
        } else {
            s->goal[0] = x;
            s->goal[1] = y;
            s->goal[2] = z;
            s->duration = w;
            s->trigger = 1.0; /* a rising edge at this sample: the block starts the motion */
            event(t, "goal_x", x);
            event(t, "goal_y", y);
            event(t, "goal_z", z);
            event(t, "goal_duration", w);
        }
        return 0;
    }
    if (!strcmp(verb, "pulse") && d == NULL) {
        int k;
        if (!number(a, &x) || x != floor(x) || x < 1 || x > H_NQ || !number(b, &y) || !number(c, &z) ||
            !(z > 0.0)) {
            printf("error pulse: expected JOINT (1..%d) TORQUE DURATION (> 0 s)\n", H_NQ);
            return 0;
        }
        for (k = 0; k < RT_MAX_PULSES && pulses[k].t_off > t; ++k) {
        }
        if (k == RT_MAX_PULSES) {
            printf("error pulse: %d pulses are acting already\n", RT_MAX_PULSES);
            return 0;
        }
        pulses[k].joint = (int)x - 1;
        pulses[k].value = y;
        pulses[k].t_off = t + z;
        {
            char name[32];
            sprintf(name, "pulse%d", (int)x);
            event(t, name, y);
            sprintf(name, "pulse%d_duration", (int)x);
            event(t, name, z);
        }
        return 0;
    }
    if (!strcmp(verb, "payload") && b == NULL && on_off(a, &flag)) {
        payload_on = flag;
        apply_payload();
        event(t, "payload_on", flag);
        return 0;
    }
    if (!strcmp(verb, "saturation") && b == NULL && on_off(a, &flag)) {
        int i;
        if (!has_saturation) {
            printf("error saturation: the scenario's controller has no saturation (umax 0)\n");
            return 0;
        }
        saturation_on = flag;
        for (i = 0; i < H_NQ; ++i) rt.s.c.umax[i] = flag ? umax0[i] : 0.0;
        event(t, "saturation", flag);
        return 0;
    }
    if (!strcmp(verb, "record") && b == NULL && on_off(a, &flag)) {
        event(t, "record", flag);
        return 0;
    }
    printf("error unknown or malformed command '%s'\n", verb);
    return 0;
}

/* the commands waiting on stdin (wait: block until one arrives); returns command()'s last action */
static int read_commands(double t, int running, int wait, int *eof)
{
    static char buffer[RT_LINE];
    static size_t used;
    int action = 0;
    for (;;) {
        struct pollfd p;
        ssize_t n;
        char *newline;
        while ((newline = memchr(buffer, '\n', used)) != NULL) {
            const size_t length = (size_t)(newline - buffer) + 1;
            int a;
            *newline = '\0';
            a = command(buffer, t, running);
            memmove(buffer, buffer + length, used - length);
            used -= length;
            if (a == 1) running = 1;
            if (a == 2) running = 0;
            if (a != 0) action = a;
            if (a == 3) return 3;
            wait = 0;
        }
        p.fd = 0;
        p.events = POLLIN;
        p.revents = 0;
        if (poll(&p, 1, wait ? -1 : 0) <= 0 || !(p.revents & (POLLIN | POLLHUP))) {
            return action;
        }
        if (used == sizeof buffer - 1) {
            used = 0; /* a line longer than any command: dropped */
            printf("error a command line is longer than %d characters\n", RT_LINE - 2);
        }
        n = read(0, buffer + used, sizeof buffer - 1 - used);
        if (n <= 0) {
            *eof = 1; /* the parent is gone: end the run */
            return 3;
        }
        used += (size_t)n;
    }
}

static void pulse_inputs(double t)
{
    int i, k;
    for (i = 0; i < H_NQ; ++i) rt.tau_in[i] = 0.0;
    for (k = 0; k < RT_MAX_PULSES; ++k) {
        if (pulses[k].t_off > t) {
            rt.tau_in[pulses[k].joint] += pulses[k].value;
        }
    }
}

static void print_sample(const simulation *s, double t)
{
    int i;
    printf("s %.6f", t);
    for (i = 0; i < H_NQ; ++i) printf(" %.6g", s->traj.S.out[0][i]);
    for (i = 0; i < H_NQ; ++i) printf(" %.6g", s->plant.S.out[0][i]);
    for (i = 0; i < H_NQ; ++i) printf(" %.6g", s->torque_cmd[i]);
    for (i = 0; i < H_NQ; ++i) printf(" %.6g", s->plant.S.out[2][i]);
    printf("\n");
}

static void print_stats(const char *tag, double t, unsigned long overruns)
{
    if (shared != NULL) {
        printf("%s plant=process plant_rtt_mean_us=%.3f plant_rtt_p99_us=%.3f plant_rtt_max_us=%.3f "
               "plant_exchanges=%ld ", tag, mean_us(&exchange), quantile_us(&exchange, 0.99),
               exchange.max_ns * 1e-3, 2 * sample_steps);
        tag = "";
    }
    printf("%s t=%.6f samples=%lu overruns=%lu latency_max_us=%.3f latency_p99_us=%.3f "
           "turnaround_mean_us=%.3f turnaround_max_us=%.3f turnaround_p99_us=%.3f "
           "ctrl_mean_us=%.3f ctrl_max_us=%.3f\n", tag, t, latency.count, overruns, latency.max_ns * 1e-3,
           quantile_us(&latency, 0.99), mean_us(&turnaround), turnaround.max_ns * 1e-3,
           quantile_us(&turnaround, 0.99), mean_us(&ctrl_time), ctrl_time.max_ns * 1e-3);
}

static const char *realtime_priority(void)
{
    struct sched_param p;
    memset(&p, 0, sizeof p);
    p.sched_priority = 50;
    if (sched_setscheduler(0, SCHED_FIFO, &p) == 0) {
        return "fifo";
    }
    return errno == EPERM ? "other(EPERM)" : "other";
}

/* the plant process: serves the controller process' requests until quit or its end */
static int plant_main(const char *name, const char *config_path)
{
    simulation *s = &rt.s;
    const pid_t parent = getppid();
    int fd, p;
    plant_mode = 1;
    read_config(config_path, &s->c);
    setup_drive(s);
    setup_plant(s);
    connect(&s->plant, 1, rt.tau_plant);
    setup_trajectory(s);
    setup_controller(s);
    setup_estimator(s);
    setup_bounds(s);
    start(&s->plant);
    fd = shm_open(name, O_RDWR, 0600);
    if (fd < 0) {
        fprintf(stderr, "rt_runner plant: cannot open the shared memory %s (errno %d)\n", name, errno);
        return 4;
    }
    shared = mmap(NULL, sizeof *shared, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
    close(fd);
    if (shared == MAP_FAILED) {
        fprintf(stderr, "rt_runner plant: cannot map the shared memory (errno %d)\n", errno);
        return 4;
    }
    shared->mapped = 1;
    sem_post(&shared->answer);
    for (;;) {
        if (!wait_slice(&shared->request)) {
            if (getppid() != parent) {
                fprintf(stderr, "rt_runner plant: the controller process is gone; the plant stops\n");
                return 4;
            }
            continue;
        }
        if (shared->kind == RT_REQ_OUTPUTS) {
            memcpy(s->c.plant_p, shared->plant_p, sizeof shared->plant_p);
            outputs(&s->plant, shared->t);
            shared->num_out = s->plant.S.num_out;
            for (p = 0; p < s->plant.S.num_out; ++p) {
                memcpy(shared->out[p], s->plant.S.out[p], sizeof shared->out[p]);
            }
        } else if (shared->kind == RT_REQ_ADVANCE) {
            memcpy(s->command, shared->command, sizeof s->command);
            memcpy(rt.tau_plant, shared->tau_plant, sizeof rt.tau_plant);
            memcpy(s->c.plant_p, shared->plant_p, sizeof shared->plant_p);
            s->n_sub = shared->n_sub;
            memcpy(s->sub_h, shared->sub_h, (size_t)s->n_sub * sizeof(double));
            memcpy(s->sub_v, shared->sub_v, (size_t)s->n_sub * H_NQ * sizeof(double));
            shared->status = plant_advance(s, shared->step);
            memcpy(shared->x, s->plant.S.x, sizeof shared->x);
        } else {
            sem_post(&shared->answer);
            return 0;
        }
        sem_post(&shared->answer);
    }
}

static void unlink_segment(void)
{
    if (shared_name[0] != '\0') {
        shm_unlink(shared_name);
        shared_name[0] = '\0';
    }
}

/* the controller side: the segment (a name of this run's own), the plant process, its ready */
static void start_plant(const char *self, const char *config_path)
{
    unsigned long bits = (unsigned long)now_ns();
    FILE *random = fopen("/dev/urandom", "rb");
    int fd;
    if (random != NULL) {
        if (fread(&bits, sizeof bits, 1, random) != 1) bits ^= (unsigned long)clock();
        fclose(random);
    }
    sprintf(shared_name, "/robogen-rt-%ld-%08lx", (long)getpid(), bits & 0xffffffffUL);
    fd = shm_open(shared_name, O_RDWR | O_CREAT | O_EXCL, 0600);
    if (fd < 0) {
        shared_name[0] = '\0';
        fail(4, "cannot create the shared memory of the plant process");
    }
    atexit(unlink_segment);
    if (ftruncate(fd, (off_t)sizeof *shared) != 0) {
        close(fd);
        fail(4, "cannot size the shared memory of the plant process");
    }
    shared = mmap(NULL, sizeof *shared, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
    close(fd);
    if (shared == MAP_FAILED) {
        shared = NULL;
        fail(4, "cannot map the shared memory of the plant process");
    }
    if (sem_init(&shared->request, 1, 0) != 0 || sem_init(&shared->answer, 1, 0) != 0) {
        fail(4, "cannot set up the semaphores of the plant process");
    }
    fflush(stdout);
    plant_pid = fork();
    if (plant_pid < 0) {
        fail(4, "cannot start the plant process");
    }
    if (plant_pid == 0) {
        execl(self, self, "--plant", shared_name, config_path, (char *)NULL);
        _exit(127);
    }
    await_plant(); /* mapped on both sides: the name goes */
    unlink_segment();
}

static void stop_plant(void)
{
    if (shared != NULL && plant_pid > 0) {
        shared->kind = RT_REQ_QUIT;
        sem_post(&shared->request);
        if (wait_slice(&shared->answer)) {
            waitpid(plant_pid, NULL, 0);
        } else {
            kill(plant_pid, SIGKILL);
            waitpid(plant_pid, NULL, 0);
        }
        plant_pid = 0;
    }
}

int main(int argc, char **argv)
{
    simulation *s = &rt.s;
    long steps, step = 0, per = 1;
    unsigned long overruns = 0, sample = 0;
    int status = 0, running = 0, eof = 0, finished = 0, decimate = 5, i;
    double deadline = 0.0, period_ns, last_stat = 0.0;
    const char *scheduler;
    if (argc == 4 && !strcmp(argv[1], "--plant")) {
        return plant_main(argv[2], argv[3]);
    }
    if (argc < 4 || argc > 6 || (argc == 6 && strcmp(argv[5], "plant-process") != 0)) {
        fprintf(stderr, "usage: rt_runner CONFIG LOG EVENTS [DECIMATE [plant-process]]\n");
        return 2;
    }
    if (argc >= 5 && (sscanf(argv[4], "%d", &decimate) != 1 || decimate < 1 || decimate > 100000)) {
        fprintf(stderr, "rt_runner: DECIMATE must be a whole number in 1..100000\n");
        return 2;
    }
    setvbuf(stdout, NULL, _IOFBF, 1 << 16);
    read_config(argv[1], &s->c);
    memcpy(plant_p0, s->c.plant_p, sizeof plant_p0);
    has_goal = !strcmp(s->c.trajectory, "free") || !strcmp(s->c.trajectory, "line");
    for (i = 0; i < H_NQ; ++i) {
        umax0[i] = s->c.umax[i];
        has_saturation |= umax0[i] != 0.0;
    }
    setup_drive(s);
    setup_plant(s);
    connect(&s->plant, 1, rt.tau_plant); /* the core's disturbance plus the pulses, as the FMU's */
    setup_trajectory(s);
    setup_controller(s);
    setup_estimator(s);
    setup_bounds(s);
    events = fopen(argv[3], "w");
    if (events == NULL) {
        fail(2, "cannot write the events file");
    }
    fprintf(events, "t,name,value\n");
    open_log(s, argv[2], 0);
    start_blocks(s);
    steps = (long)floor(s->c.t_end / s->c.dt + 0.5);
    if (s->has_ctrl && s->ctrl.ratio[0] > 0) {
        per = s->ctrl.ratio[0];
    } else if (s->traj.ratio[0] > 0) {
        per = s->traj.ratio[0];
    }
    period_ns = floor((double)per * s->c.dt * 1e9 + 0.5);
    sample_steps = per;
    scheduler = realtime_priority();
    if (argc == 6) {
        start_plant(argv[0], argv[1]); /* after the scheduler: the plant process inherits it */
    }
    printf("ready dt=%.9g period=%.9g steps=%ld nq=%d scheduler=%s saturation=%d goal=%d plant=%s\n",
           s->c.dt, (double)per * s->c.dt, steps, H_NQ, scheduler, has_saturation, has_goal,
           shared != NULL ? "process" : "inline");
    fflush(stdout);
    while (!finished) {
        const double t = step * s->c.dt;
        double wake, begin, end;
        int action, k;
        if (!running) {
            fflush(stdout);
            action = read_commands(t, running, 1, &eof);
            if (action == 3) break;
            if (action == 1) {
                running = 1;
                deadline = now_ns();
            }
            continue;
        }
        {
            struct timespec at;
            at.tv_sec = (time_t)floor(deadline * 1e-9);
            at.tv_nsec = (long)(deadline - 1e9 * (double)at.tv_sec);
            while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &at, NULL) == EINTR) {
            }
        }
        wake = now_ns();
        action = read_commands(t, running, 0, &eof);
        if (action == 3) break;
        if (action == 2) {
            running = 0;
            continue;
        }
        add_sample(&latency, wake - deadline); /* a sample computed: its wake-up's lateness */
        for (k = 0; k < per; ++k, ++step) {
            const double tk = step * s->c.dt;
            begin = k == 0 ? now_ns() : 0.0;
            status = step_outputs(s, step);
            if (k == 0) add_sample(&ctrl_time, now_ns() - begin);
            if (s->traj_hit) {
                s->trigger = 0.0; /* the edge was seen */
            }
            if (status != 0 || step == steps) {
                finished = step == steps; /* its outputs (and log row) are the run's last */
                break;
            }
            pulse_inputs(tk);
            for (i = 0; i < H_NQ; ++i) rt.tau_plant[i] = s->disturbance[i] + rt.tau_in[i];
            status = step_advance(s, step);
            if (status != 0) {
                break;
            }
        }
        end = now_ns();
        add_sample(&turnaround, end - wake);
        if (shared != NULL) {
            add_sample(&exchange, exchange_ns);
            exchange_ns = 0.0;
        }
        deadline += period_ns;
        if (end > deadline) {
            ++overruns;
        }
        if (sample++ % (unsigned long)decimate == 0) {
            print_sample(s, t);
        }
        if (end - last_stat > 0.25e9) {
            print_stats("stat", t, overruns);
            last_stat = end;
        }
        fflush(stdout);
        if (status != 0) {
            break;
        }
    }
    stop_plant();
    close_log();
    fclose(events);
    if (status == 0 && !finished) {
        status = RT_EXIT_QUIT;
    }
    print_stats("stats", step * s->c.dt, overruns);
    printf("end %d%s\n", status, eof ? " eof" : "");
    fflush(stdout);
    return status == RT_EXIT_QUIT || status == 0 || status == EXIT_JOINT_LIMIT ? 0 : status;
}
