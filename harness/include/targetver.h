/* Visual C wizard header: nothing to target here. */
