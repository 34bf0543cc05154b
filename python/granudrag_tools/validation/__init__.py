"""The validation studies of docs/validation and the reports' tables."""
