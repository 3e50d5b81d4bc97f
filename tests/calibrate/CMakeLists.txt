# tests for calibrate
