# ctest script: the chain of CELLS cells solved by `ergon run` and by the hand-written
# SUNDIALS program (chain_ida_reference) must give the same CSV within 1e-5 absolute.
# Variables: BENCH (chain_benchmark), ERGON, REFERENCE (chain_ida_reference), COMPARE
# (csv_compare), DIR (a scratch directory), CELLS.
cmake_minimum_required(VERSION 3.25)
file(MAKE_DIRECTORY "${DIR}")
set(model "${DIR}/chain-${CELLS}.bgm")

# The chain's model file, then both runs, then the comparison; any failure fails the test.
execute_process(COMMAND "${BENCH}" --write-model ${CELLS} "${model}" COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND "${ERGON}" run "${model}" -q -o "${DIR}/ergon.csv" COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND "${REFERENCE}" ${CELLS} --out "${DIR}/reference.csv" COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND "${COMPARE}" "${DIR}/ergon.csv" "${DIR}/reference.csv" --abs 1e-5
                COMMAND_ERROR_IS_FATAL ANY)
