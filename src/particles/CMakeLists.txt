# sources of src/particles are added here
