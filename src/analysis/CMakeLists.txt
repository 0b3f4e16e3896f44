# sources of src/analysis are added here
