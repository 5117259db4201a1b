/* fmi2CallbackLogger for the FMU loader: formats the printf-style message and passes the text
   to the sink that the component environment points to. */
#include <stdarg.h>
#include <stdio.h>

typedef void (*ridefmu_sink)(void *environment, const char *instance, unsigned status,
                             const char *category, const char *message);

/* The component environment starts with the sink. */
struct ridefmu_environment {
    ridefmu_sink sink;
};

void ridefmu_logger(void *environment, const char *instance, unsigned status, const char *category,
                    const char *format, ...) {
    char message[4096];
    va_list args;
    va_start(args, format);
    vsnprintf(message, sizeof message, format ? format : "", args);
    va_end(args);
    struct ridefmu_environment *env = environment;
    if (env && env->sink) {
        env->sink(environment, instance ? instance : "", status, category ? category : "", message);
    }
}
