ERROR "Boom %d $"
