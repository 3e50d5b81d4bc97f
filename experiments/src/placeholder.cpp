namespace demcal::exp {}
