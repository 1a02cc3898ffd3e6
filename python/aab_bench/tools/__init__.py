"""Small programs the measurements run as their own processes (fmpy's runs, timed whole-process
like aab's), and the oscillator FMU's description."""
