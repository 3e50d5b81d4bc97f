namespace demcal::cal {}
