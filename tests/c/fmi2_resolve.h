/*
 * Every function of the official fmi2Functions.h, declared as a pointer of its header
 * type and resolved by name from a library opened with dlopen. Shared by the C tests.
 */
#ifndef FMI2_RESOLVE_H
#define FMI2_RESOLVE_H

#include <dlfcn.h>
#include <stdio.h>

#include "fmi2Functions.h"

#define FMI2_FUNCTIONS(X)                                                              \
    X(GetTypesPlatform) X(GetVersion) X(SetDebugLogging) X(Instantiate) X(FreeInstance) \
    X(SetupExperiment) X(EnterInitializationMode) X(ExitInitializationMode) X(Terminate) \
    X(Reset) X(GetReal) X(GetInteger) X(GetBoolean) X(GetString) X(SetReal)            \
    X(SetInteger) X(SetBoolean) X(SetString) X(GetFMUstate) X(SetFMUstate)             \
    X(FreeFMUstate) X(SerializedFMUstateSize) X(SerializeFMUstate)                     \
    X(DeSerializeFMUstate) X(GetDirectionalDerivative) X(EnterEventMode)               \
    X(NewDiscreteStates) X(EnterContinuousTimeMode) X(CompletedIntegratorStep)         \
    X(SetTime) X(SetContinuousStates) X(GetDerivatives) X(GetEventIndicators)          \
    X(GetContinuousStates) X(GetNominalsOfContinuousStates)                            \
    X(SetRealInputDerivatives) X(GetRealOutputDerivatives) X(DoStep) X(CancelStep)     \
    X(GetStatus) X(GetRealStatus) X(GetIntegerStatus) X(GetBooleanStatus)              \
    X(GetStringStatus)

#define FMI2_DECLARE(name) static fmi2##name##TYPE *name;
FMI2_FUNCTIONS(FMI2_DECLARE)

/* Resolve every function; returns how many are missing (each is reported). */
static int fmi2_resolve(void *library) {
    int missing = 0;
#define FMI2_RESOLVE(name)                                                             \
    name = (fmi2##name##TYPE *)dlsym(library, "fmi2" #name);                          \
    if (!name) {                                                                       \
        fprintf(stderr, "missing export fmi2" #name "\n");                            \
        missing++;                                                                     \
    }
    FMI2_FUNCTIONS(FMI2_RESOLVE)
    return missing;
}

#endif
