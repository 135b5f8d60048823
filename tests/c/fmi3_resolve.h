/*
 * Every function of the official fmi3Functions.h, declared as a pointer of its header
 * type and resolved by name from a library opened with dlopen.
 */
#ifndef FMI3_RESOLVE_H
#define FMI3_RESOLVE_H

#include <dlfcn.h>
#include <stdio.h>

#include "fmi3Functions.h"

#define FMI3_FUNCTIONS(X)                                                                \
    X(GetVersion) X(SetDebugLogging) X(InstantiateModelExchange)                         \
    X(InstantiateCoSimulation) X(InstantiateScheduledExecution) X(FreeInstance)          \
    X(EnterInitializationMode) X(ExitInitializationMode) X(EnterEventMode) X(Terminate)  \
    X(Reset) X(GetFloat32) X(GetFloat64) X(GetInt8) X(GetUInt8) X(GetInt16)             \
    X(GetUInt16) X(GetInt32) X(GetUInt32) X(GetInt64) X(GetUInt64) X(GetBoolean)        \
    X(GetString) X(GetBinary) X(GetClock) X(SetFloat32) X(SetFloat64) X(SetInt8)        \
    X(SetUInt8) X(SetInt16) X(SetUInt16) X(SetInt32) X(SetUInt32) X(SetInt64)           \
    X(SetUInt64) X(SetBoolean) X(SetString) X(SetBinary) X(SetClock)                    \
    X(GetNumberOfVariableDependencies) X(GetVariableDependencies) X(GetFMUState)        \
    X(SetFMUState) X(FreeFMUState) X(SerializedFMUStateSize) X(SerializeFMUState)       \
    X(DeserializeFMUState) X(GetDirectionalDerivative) X(GetAdjointDerivative)          \
    X(EnterConfigurationMode) X(ExitConfigurationMode) X(GetIntervalDecimal)            \
    X(GetIntervalFraction) X(GetShiftDecimal) X(GetShiftFraction) X(SetIntervalDecimal) \
    X(SetIntervalFraction) X(SetShiftDecimal) X(SetShiftFraction)                       \
    X(EvaluateDiscreteStates) X(UpdateDiscreteStates) X(EnterContinuousTimeMode)        \
    X(CompletedIntegratorStep) X(SetTime) X(SetContinuousStates)                        \
    X(GetContinuousStateDerivatives) X(GetEventIndicators) X(GetContinuousStates)       \
    X(GetNominalsOfContinuousStates) X(GetNumberOfEventIndicators)                      \
    X(GetNumberOfContinuousStates) X(EnterStepMode) X(GetOutputDerivatives) X(DoStep)   \
    X(ActivateModelPartition)

#define FMI3_DECLARE(name) static fmi3##name##TYPE *name;
FMI3_FUNCTIONS(FMI3_DECLARE)

/* Resolve every function; returns how many are missing (each is reported). */
static int fmi3_resolve(void *library) {
    int missing = 0;
#define FMI3_RESOLVE(name)                                                               \
    name = (fmi3##name##TYPE *)dlsym(library, "fmi3" #name);                            \
    if (!name) {                                                                         \
        fprintf(stderr, "missing export fmi3" #name "\n");                              \
        missing++;                                                                       \
    }
    FMI3_FUNCTIONS(FMI3_RESOLVE)
    return missing;
}

#endif
