# src/model: plain host data (Model, walls input, rotation schedule, accumulation); headers only
