# perception
