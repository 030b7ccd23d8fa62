# ctest script: MuJoCo's inverse dynamics of the RRP robot (robot_mujoco_benchmark) against
# the tests' Newton-Euler and Eq. 2, and its columns against `ergon run`'s of the same names.
# Variables: MUJOCO (robot_mujoco_benchmark), CHECK (robot_mujoco_check), ERGON, MODEL
# (models/robot-rrp/robot.bgm), DIR (a scratch directory).
cmake_minimum_required(VERSION 3.25)
file(MAKE_DIRECTORY "${DIR}")

# Both runs, then the check; any failure fails the test.
execute_process(COMMAND "${MUJOCO}" --out "${DIR}/mujoco.csv" COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND "${ERGON}" run "${MODEL}" -q -o "${DIR}/ergon.csv" COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND "${CHECK}" "${DIR}/mujoco.csv" "${DIR}/ergon.csv" COMMAND_ERROR_IS_FATAL ANY)
