# sources of src/walls are added here
