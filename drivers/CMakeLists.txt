# Device implementations (simulators and hardware) arrive with the driver-interface work.
